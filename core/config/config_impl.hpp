#pragma once
// Template definitions of ConfigNode (included by config.hpp).
#include <sstream>
#include <type_traits>

namespace mvp {

namespace config_detail {
template <typename T>
std::string typeName() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean (true/false)";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "a list or value of the expected type";
}
}  // namespace config_detail

template <typename T>
T ConfigNode::convert(const YAML::Node& value, const std::string& key) const {
  try {
    if constexpr (std::is_same_v<T, std::string>) {
      if (!value.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
    }
    return value.as<T>();
  } catch (const YAML::Exception&) {
    std::string shown;
    if (value.IsScalar()) shown = "'" + value.Scalar() + "'";
    else if (value.IsSequence()) shown = "a list";
    else if (value.IsMap()) shown = "a map";
    else shown = "nothing";
    fail(key, "expected " + config_detail::typeName<T>() + ", got " + shown);
  }
}

template <typename T>
void ConfigNode::checkRange(const T& value, const std::string& key, T lo, T hi) const {
  if (value < lo || value > hi) {
    std::ostringstream reason;
    reason << "value " << value << " out of range [" << lo << ", " << hi << "]";
    fail(key, reason.str());
  }
}

template <typename T>
T ConfigNode::get(const std::string& key) const {
  return convert<T>(*lookup(key, true), key);
}

template <typename T>
T ConfigNode::get(const std::string& key, const T& fallback) const {
  const std::optional<YAML::Node> value = lookup(key, false);
  if (!value) return fallback;
  return convert<T>(*value, key);
}

template <typename T>
T ConfigNode::getInRange(const std::string& key, T lo, T hi) const {
  const T value = get<T>(key);
  checkRange(value, key, lo, hi);
  return value;
}

template <typename T>
T ConfigNode::getInRange(const std::string& key, const T& fallback, T lo, T hi) const {
  const T value = get<T>(key, fallback);
  checkRange(value, key, lo, hi);
  return value;
}

}  // namespace mvp
