#include "factors/factor.hpp"

#include <cmath>
#include <set>

namespace mvp {

void Factor::setKeys(std::vector<Key> keys, std::size_t expected_count) {
  if (keys.size() != expected_count) {
    throw Error(type() + " factor", "keys",
                "expected " + std::to_string(expected_count) + " keys, got " + std::to_string(keys.size()));
  }
  std::set<Key> seen;
  for (const Key& key : keys) {
    if (!seen.insert(key).second) throw Error(type() + " factor", "keys", "key " + key.str() + " appears twice");
  }
  keys_ = std::move(keys);
}

void Factor::requireFinite(const double* values, int count, const std::string& what) const {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) {
      std::string on;
      for (const Key& key : keys_) on += (on.empty() ? "" : ",") + key.str();
      throw Error(type() + " factor" + (on.empty() ? "" : " on " + on), what,
                  "measurement is not finite (entry " + std::to_string(i) + " is " + std::to_string(values[i]) + ")");
    }
  }
}

std::unique_ptr<Factor> createFactor(const ConfigNode& entry, const FactorContext& context) {
  const std::string type = entry.get<std::string>("type");
  std::unique_ptr<Factor> factor = FactorRegistry::instance().create(type, "factor");
  std::vector<Key> keys;
  for (const std::string& text : entry.get<std::vector<std::string>>("keys")) {
    try {
      keys.push_back(Key::parse(text));
    } catch (const Error& e) {
      entry.fail("keys", e.reason());
    }
  }
  try {
    factor->configure(keys, entry.child("params", true), context);
  } catch (const Error& e) {
    // Errors from ConfigNode already name the file and key; others get the entry's path added.
    if (e.source() == entry.source()) throw;
    entry.fail(e.location().empty() ? "params" : "params." + e.location(), e.source() + ": " + e.reason());
  }
  if (entry.has("loss")) factor->setLoss(RobustLoss::fromConfig(entry.child("loss")));
  return factor;
}

}  // namespace mvp
