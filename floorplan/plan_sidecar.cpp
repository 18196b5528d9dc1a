#include "floorplan/plan_sidecar.hpp"

#include <filesystem>

#include "core/config/config.hpp"
#include "core/config/yaml_file.hpp"

namespace mvp {
namespace {

PlanSidecar readSidecar(const Config& config) {
  const ConfigNode root = config.root();
  if (!root.yaml().IsMap() && !root.yaml().IsNull()) {
    throw Error(config.source(), "", "a plan sidecar must be a YAML map of keys");
  }
  PlanSidecar sidecar;
  if (root.has("resolution")) sidecar.resolution_m = root.getInRange<double>("resolution", 1e-4, 1.0);
  if (root.has("origin")) {
    const auto origin = root.get<std::vector<double>>("origin");
    if (origin.size() != 2) root.fail("origin", "expected [x, y] in metres");
    for (double v : origin) {
      if (!std::isfinite(v) || std::abs(v) > 1e7) root.fail("origin", "coordinates must be finite metres");
    }
    sidecar.origin_m = Eigen::Vector2d(origin[0], origin[1]);
  }
  if (root.has("dxf_units")) {
    sidecar.dxf_unit_m = unitNameToMetres(root.get<std::string>("dxf_units"), config.source() + " key dxf_units");
  }
  if (root.has("layers")) sidecar.layers = LayerTable::fromConfig(root.child("layers"));
  if (root.has("georeference")) {
    const ConfigNode geo = root.child("georeference");
    Georeference g;
    g.latitude_deg = geo.getInRange<double>("latitude_deg", -90.0, 90.0);
    g.longitude_deg = geo.getInRange<double>("longitude_deg", -180.0, 180.0);
    g.height_m = geo.getInRange<double>("height_m", 0.0, -1000.0, 10000.0);
    g.heading_deg = geo.getInRange<double>("heading_deg", 0.0, -360.0, 360.0);
    sidecar.georeference = g;
  }
  config.rejectUnusedKeys();
  return sidecar;
}

}  // namespace

std::string sidecarPathFor(const std::string& plan_path) {
  return std::filesystem::path(plan_path).replace_extension(".yaml").string();
}

PlanSidecar loadSidecarFor(const std::string& plan_path) {
  const std::string path = sidecarPathFor(plan_path);
  if (path == plan_path || !std::filesystem::exists(path)) return {};
  return loadPlanSidecar(path);
}

// An empty sidecar (or one with only comments) is valid and sets nothing.
PlanSidecar loadPlanSidecar(const std::string& yaml_path) {
  if (loadYamlFile(yaml_path).IsNull()) return {};
  return readSidecar(Config::load(yaml_path));
}

PlanSidecar parsePlanSidecar(const std::string& yaml_text, const std::string& source_name) {
  if (parseYamlString(yaml_text, source_name).IsNull()) return {};
  return readSidecar(Config::fromString(yaml_text, source_name));
}

double unitNameToMetres(const std::string& name, const std::string& source) {
  if (name == "m") return 1.0;
  if (name == "dm") return 0.1;
  if (name == "cm") return 0.01;
  if (name == "mm") return 0.001;
  if (name == "in") return 0.0254;
  if (name == "ft") return 0.3048;
  throw Error(source, "", "unknown length unit '" + name + "' (expected m, dm, cm, mm, in or ft)");
}

}  // namespace mvp
