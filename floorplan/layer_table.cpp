#include "floorplan/layer_table.hpp"

#include <algorithm>
#include <cctype>

namespace mvp {
namespace {

// Hilti 2026 floor-1 CAD layers, plus the `Walls` layer of generic exports. Facing walls (Vormauerungen)
// are masonry skins on interior walls; windows are mapped to exterior because the facade with its window
// frames is what the `masks_with_windows` rasters draw as wall, and a camera sees it as the facade.
constexpr const char* kBuiltinTable = R"(
default: ignore
map:
  - {name: "010 Aussenwände", class: exterior}
  - {name: "015 Innenwände", class: interior}
  - {name: "020 Stützen", class: column}
  - {name: "019 Vormauerungen", class: interior}
  - {name: "010 Fenster", class: exterior}
  - {name: "Walls", class: wall}
)";

std::string lowerAscii(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

LayerRole layerRoleFromString(const std::string& text, const ConfigNode& node, const std::string& key) {
  if (text == "exterior") return LayerRole::Exterior;
  if (text == "interior") return LayerRole::Interior;
  if (text == "column") return LayerRole::Column;
  if (text == "wall") return LayerRole::Wall;
  if (text == "ignore") return LayerRole::Ignore;
  node.fail(key, "unknown layer class '" + text + "' (expected exterior, interior, column, wall or ignore)");
}

std::string toString(LayerRole role) {
  switch (role) {
    case LayerRole::Exterior: return "exterior";
    case LayerRole::Interior: return "interior";
    case LayerRole::Column: return "column";
    case LayerRole::Wall: return "wall";
    case LayerRole::Ignore: return "ignore";
  }
  return "ignore";
}

LayerTable LayerTable::fromConfig(const ConfigNode& node) {
  LayerTable table;
  table.default_role_ = layerRoleFromString(node.get<std::string>("default", "ignore"), node, "default");
  for (const ConfigNode& entry : node.list("map")) {
    const auto name = entry.get<std::string>("name");
    if (name.empty()) entry.fail("name", "empty layer name");
    table.entries_[name] = layerRoleFromString(entry.get<std::string>("class"), entry, "class");
  }
  return table;
}

LayerTable LayerTable::builtinDefault() {
  const Config config = Config::fromString(kBuiltinTable, "built-in DXF layer table");
  LayerTable table = fromConfig(config.root());
  config.rejectUnusedKeys();
  return table;
}

LayerRole LayerTable::roleOf(const std::string& layer) const {
  if (const auto it = entries_.find(layer); it != entries_.end()) return it->second;
  const std::string lowered = lowerAscii(layer);
  for (const auto& [name, role] : entries_) {
    if (lowerAscii(name) == lowered) return role;
  }
  return default_role_;
}

}  // namespace mvp
