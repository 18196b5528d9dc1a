#include "core/config/config.hpp"

#include <filesystem>
#include <fstream>

#include "core/config/yaml_file.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

std::string elementLabel(const YAML::Node& element, std::size_t index) {
  if (element.IsMap() && element["name"] && element["name"].IsScalar()) return element["name"].Scalar();
  return std::to_string(index);
}

// Overlay `over` onto `base` (both already loaded): maps merge recursively, sequences of named maps merge
// by name, everything else is replaced.
YAML::Node merge(const YAML::Node& base, const YAML::Node& over);

bool isNamedList(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) return false;
  for (const auto& element : node) {
    if (!element.IsMap() || !element["name"]) return false;
  }
  return true;
}

YAML::Node mergeNamedLists(const YAML::Node& base, const YAML::Node& over) {
  YAML::Node result(YAML::NodeType::Sequence);
  std::vector<bool> consumed(over.size(), false);
  for (const auto& element : base) {
    YAML::Node merged = YAML::Clone(element);
    for (std::size_t i = 0; i < over.size(); ++i) {
      if (over[i]["name"].Scalar() == element["name"].Scalar()) {
        merged.reset(merge(element, over[i]));
        consumed[i] = true;
      }
    }
    result.push_back(merged);
  }
  for (std::size_t i = 0; i < over.size(); ++i) {
    if (!consumed[i]) result.push_back(YAML::Clone(over[i]));
  }
  return result;
}

YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (base.IsMap() && over.IsMap()) {
    YAML::Node result = YAML::Clone(base);
    for (const auto& entry : over) {
      const std::string key = entry.first.Scalar();
      result[key] = result[key] ? merge(result[key], entry.second) : YAML::Clone(entry.second);
    }
    return result;
  }
  if (isNamedList(base) && isNamedList(over)) return mergeNamedLists(base, over);
  return YAML::Clone(over);
}

YAML::Node loadWithBase(const std::string& path, int depth) {
  if (depth > 16) throw Error(path, "key base", "too many nested base files (a cycle?)");
  YAML::Node tree = loadYamlFile(path);
  if (!tree || tree.IsNull()) throw Error(path, "", "empty configuration file");
  if (!tree.IsMap()) throw Error(path, "", "a configuration must be a YAML map at top level");
  if (!tree["base"]) return tree;
  if (!tree["base"].IsScalar()) throw Error(path, "key base", "expected a file path");
  const fs::path base_path = fs::path(path).parent_path() / tree["base"].Scalar();
  if (!fs::exists(base_path)) throw Error(path, "key base", "base file not found: " + base_path.string());
  YAML::Node base = loadWithBase(base_path.string(), depth + 1);
  tree.remove("base");
  return merge(base, tree);
}

void collectUnused(const YAML::Node& node, const std::string& path, const std::set<std::string>& used,
                   std::vector<std::string>* unused) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string child = path.empty() ? entry.first.Scalar() : path + "." + entry.first.Scalar();
      if (!used.count(child)) {
        unused->push_back(child);
        continue;
      }
      collectUnused(entry.second, child, used, unused);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (!node[i].IsMap()) continue;  // lists of scalars are values, read whole
      collectUnused(node[i], path + "[" + elementLabel(node[i], i) + "]", used, unused);
    }
  }
}

void markSubtree(const YAML::Node& node, const std::string& path, std::set<std::string>* used) {
  used->insert(path);
  if (node.IsMap()) {
    for (const auto& entry : node) markSubtree(entry.second, path + "." + entry.first.Scalar(), used);
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      markSubtree(node[i], path + "[" + elementLabel(node[i], i) + "]", used);
    }
  }
}

std::vector<std::string> splitPath(const std::string& dotted) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    parts.push_back(dotted.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

}  // namespace

// ---------------------------------------------------------------- ConfigNode

ConfigNode::ConfigNode(YAML::Node node, std::string path, std::shared_ptr<Shared> shared)
    : node_(std::move(node)), path_(std::move(path)), shared_(std::move(shared)) {}

std::string ConfigNode::keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void ConfigNode::fail(const std::string& key, const std::string& reason) const {
  throw Error(shared_->source, "key " + (key.empty() ? path_ : keyPath(key)), reason);
}

bool ConfigNode::has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node& node = node_;
  return static_cast<bool>(node[key]);
}

std::optional<YAML::Node> ConfigNode::lookup(const std::string& key, bool required) const {
  if (node_ && !node_.IsNull() && !node_.IsMap()) fail("", "expected a map");
  const YAML::Node& node = node_;
  if (!node_.IsMap() || !node[key]) {
    if (required) fail(key, "required key is missing");
    return std::nullopt;
  }
  shared_->used.insert(keyPath(key));
  return node[key];
}

ConfigNode ConfigNode::child(const std::string& key, bool optional) const {
  const std::optional<YAML::Node> value = lookup(key, !optional);
  if (!value || value->IsNull()) return ConfigNode(YAML::Node(YAML::NodeType::Map), keyPath(key), shared_);
  if (!value->IsMap()) fail(key, "expected a map");
  return ConfigNode(*value, keyPath(key), shared_);
}

std::vector<ConfigNode> ConfigNode::list(const std::string& key, bool optional) const {
  const std::optional<YAML::Node> found = lookup(key, !optional);
  std::vector<ConfigNode> elements;
  if (!found || found->IsNull()) return elements;
  const YAML::Node& value = *found;
  if (!value.IsSequence()) fail(key, "expected a list");
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string element_path = keyPath(key) + "[" + elementLabel(value[i], i) + "]";
    if (!value[i].IsMap()) throw Error(shared_->source, "key " + element_path, "expected a map");
    shared_->used.insert(element_path);
    elements.emplace_back(value[i], element_path, shared_);
  }
  return elements;
}

void ConfigNode::markAllUsed() const { markSubtree(node_, path_, &shared_->used); }

// ---------------------------------------------------------------- Config

Config::Config(YAML::Node tree, std::string source)
    : tree_(std::move(tree)), shared_(std::make_shared<ConfigNode::Shared>()) {
  shared_->source = std::move(source);
}

Config Config::load(const std::string& path) { return Config(loadWithBase(path, 0), path); }

Config Config::fromString(const std::string& text, const std::string& source_name) {
  YAML::Node tree = parseYamlString(text, source_name);
  if (!tree.IsMap()) throw Error(source_name, "", "a configuration must be a YAML map at top level");
  return Config(tree, source_name);
}

void Config::applyOverride(const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw Error("--set " + assignment, "", "expected key.path=value");
  }
  const std::vector<std::string> parts = splitPath(assignment.substr(0, eq));
  YAML::Node value = parseYamlString(assignment.substr(eq + 1), "--set " + assignment);
  YAML::Node node = tree_;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (node.IsSequence()) {
      bool found = false;
      for (std::size_t k = 0; k < node.size() && !found; ++k) {
        if (elementLabel(node[k], k) == part || std::to_string(k) == part) {
          node.reset(node[k]);
          found = true;
        }
      }
      if (!found) throw Error("--set " + assignment, "key " + part, "no list element with this name or index");
    } else {
      if (!node[part]) node[part] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[part]);
    }
  }
  if (node.IsSequence()) throw Error("--set " + assignment, "", "cannot assign a key inside a list");
  node[parts.back()] = value;
}

ConfigNode Config::root() const { return ConfigNode(tree_, "", shared_); }

void Config::rejectUnusedKeys() const {
  std::vector<std::string> unused;
  collectUnused(tree_, "", shared_->used, &unused);
  if (!unused.empty()) {
    std::string also;
    if (unused.size() > 1) also = " (and " + std::to_string(unused.size() - 1) + " more)";
    throw Error(shared_->source, "key " + unused.front(), "unknown key" + also);
  }
}

std::string Config::dump() const {
  YAML::Emitter out;
  out << tree_;
  return std::string(out.c_str()) + "\n";
}

void Config::write(const std::string& path) const {
  std::ofstream file(path);
  if (!file) throw Error(path, "", "cannot write the effective configuration");
  file << "# Effective configuration (base files merged, --set overrides applied)\n" << dump();
}

}  // namespace mvp
