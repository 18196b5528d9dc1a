#pragma once
// Checked access to a YAML configuration. Every read records its key path; after all modules have been
// configured, Config::rejectUnusedKeys() fails on any key nobody read (typos must not fall back to
// defaults silently). Errors name the file and the full key path, e.g. "modules[tracker].params.fast_th".
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "core/error.hpp"

namespace mvp {

class ConfigNode {
 public:
  struct Shared {
    std::string source;             // file the configuration came from
    std::set<std::string> used;     // key paths that were read
  };

  ConfigNode(YAML::Node node, std::string path, std::shared_ptr<Shared> shared);

  bool has(const std::string& key) const;

  // Required value; Error when missing or of the wrong type.
  template <typename T>
  T get(const std::string& key) const;
  // Optional value with its default.
  template <typename T>
  T get(const std::string& key, const T& fallback) const;
  // Required/optional numeric value checked against [lo, hi].
  template <typename T>
  T getInRange(const std::string& key, T lo, T hi) const;
  template <typename T>
  T getInRange(const std::string& key, const T& fallback, T lo, T hi) const;

  // Child map; required unless `optional`, in which case a missing child is an empty map.
  ConfigNode child(const std::string& key, bool optional = false) const;
  // Elements of a sequence of maps (each element's path uses its `name` field when present).
  std::vector<ConfigNode> list(const std::string& key, bool optional = false) const;

  // Marks every key under this node as read (for blocks passed whole to a library).
  void markAllUsed() const;

  const std::string& path() const { return path_; }
  const std::string& source() const { return shared_->source; }
  const YAML::Node& yaml() const { return node_; }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

 private:
  std::string keyPath(const std::string& key) const;
  // The value at `key` (marked as read), or nullopt when absent and not required.
  std::optional<YAML::Node> lookup(const std::string& key, bool required) const;
  template <typename T>
  T convert(const YAML::Node& value, const std::string& key) const;
  template <typename T>
  void checkRange(const T& value, const std::string& key, T lo, T hi) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<Shared> shared_;
};

// A whole configuration file: `base:` includes resolved, `--set` overrides applied.
class Config {
 public:
  // Loads `path`; a `base: other.yaml` key (relative to the file) is loaded first and this file is merged
  // over it: maps merge key by key, lists of named entries merge by `name`, other values replace.
  static Config load(const std::string& path);
  static Config fromString(const std::string& text, const std::string& source_name);

  // "a.b.c=value": the value is parsed as YAML; a list element is addressed by its `name` or its index.
  void applyOverride(const std::string& assignment);

  ConfigNode root() const;
  // Throws Error naming the first key (full path) that no reader asked for.
  void rejectUnusedKeys() const;
  // The effective configuration, as YAML text.
  std::string dump() const;
  void write(const std::string& path) const;
  const std::string& source() const { return shared_->source; }

 private:
  Config(YAML::Node tree, std::string source);
  YAML::Node tree_;
  std::shared_ptr<ConfigNode::Shared> shared_;
};

}  // namespace mvp

#include "core/config/config_impl.hpp"
