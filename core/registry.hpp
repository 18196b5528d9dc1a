#pragma once
// String-keyed creator map, one per base type (factors, pipeline modules, ...). Plugins register from a
// static initializer in their own .cpp with MVP_REGISTER; the map lives behind a function-local static so
// registration order across translation units does not matter.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace mvp {

template <typename Base>
class Registry {
 public:
  using Creator = std::function<std::unique_ptr<Base>()>;

  static Registry& instance() {
    static Registry registry;
    return registry;
  }

  // `kind` names what is registered ("module", "factor") in error messages.
  void add(const std::string& name, Creator creator, const std::string& kind) {
    if (!creators_.emplace(name, std::move(creator)).second) {
      throw Error(kind + " registry", "", "duplicate " + kind + " type '" + name + "'");
    }
  }

  bool contains(const std::string& name) const { return creators_.count(name) > 0; }

  std::unique_ptr<Base> create(const std::string& name, const std::string& kind) const {
    const auto it = creators_.find(name);
    if (it == creators_.end()) {
      throw Error(kind + " registry", "", "unknown " + kind + " type '" + name + "'; known: " + joinedNames());
    }
    return it->second();
  }

  std::vector<std::string> list() const {
    std::vector<std::string> names;
    for (const auto& [name, creator] : creators_) names.push_back(name);
    return names;
  }

 private:
  std::string joinedNames() const {
    std::string joined;
    for (const auto& [name, creator] : creators_) joined += (joined.empty() ? "" : ", ") + name;
    return joined.empty() ? "(none)" : joined;
  }

  std::map<std::string, Creator> creators_;
};

namespace detail {
template <typename Base, typename Derived>
struct Registrar {
  Registrar(const char* name, const char* kind) {
    Registry<Base>::instance().add(name, [] { return std::make_unique<Derived>(); }, kind);
  }
};
}  // namespace detail

}  // namespace mvp

#define MVP_REGISTRY_CONCAT_INNER(a, b) a##b
#define MVP_REGISTRY_CONCAT(a, b) MVP_REGISTRY_CONCAT_INNER(a, b)
// MVP_REGISTER(Base, Derived, "name", "kind") at namespace scope in the plugin's .cpp.
#define MVP_REGISTER(Base, Derived, name, kind)                                      \
  static const ::mvp::detail::Registrar<Base, Derived> MVP_REGISTRY_CONCAT(          \
      mvp_registrar_, __COUNTER__)(name, kind)
