#pragma once
// Which DXF layers hold which walls. A YAML table maps layer names to a role; layers it does not name
// take the table's default (normally `ignore`). The built-in default covers the Hilti 2026 CAD's German
// layers and the generic `Walls` layer of common exports.
#include <map>
#include <string>

#include "core/config/config.hpp"

namespace mvp {

enum class LayerRole {
  Exterior,  // facade walls
  Interior,  // partitions
  Column,    // structural columns
  Wall,      // walls of unstated kind: exterior/interior decided from the building outline
  Ignore,
};

LayerRole layerRoleFromString(const std::string& text, const ConfigNode& node, const std::string& key);
std::string toString(LayerRole role);

class LayerTable {
 public:
  // Reads `{default: ROLE, map: [{name: LAYER, class: ROLE}, ...]}` through checked config access.
  static LayerTable fromConfig(const ConfigNode& node);
  // The built-in table (its YAML text is in layer_table.cpp and printed in docs/floorplan.md).
  static LayerTable builtinDefault();

  // Role of `layer`; names compare exactly, then ASCII-case-insensitively.
  LayerRole roleOf(const std::string& layer) const;
  const std::map<std::string, LayerRole>& entries() const { return entries_; }

 private:
  std::map<std::string, LayerRole> entries_;
  LayerRole default_role_ = LayerRole::Ignore;
};

}  // namespace mvp
