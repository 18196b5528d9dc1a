#pragma once
// The sidecar YAML of a plan file (`floor_1.png` -> `floor_1.yaml`, `floorplan.dxf` -> `floorplan.yaml`).
// Every key is optional; unknown keys are an error.
//   resolution: 0.01            # m/px of the raster
//   origin: [0.0, 0.0]          # plan position (m) of the bottom-left pixel centre
//   dxf_units: m                # m | dm | cm | mm | in | ft, when the DXF has no usable $INSUNITS
//   layers: {default: ignore, map: [{name: "Walls", class: wall}]}   # DXF layer table (layer_table.hpp)
//   georeference: {latitude_deg, longitude_deg, height_m, heading_deg}
#include <Eigen/Core>
#include <optional>
#include <string>

#include "floorplan/georeference.hpp"
#include "floorplan/layer_table.hpp"

namespace mvp {

struct PlanSidecar {
  std::optional<double> resolution_m;
  std::optional<Eigen::Vector2d> origin_m;
  std::optional<double> dxf_unit_m;  // metres per DXF drawing unit
  std::optional<LayerTable> layers;
  std::optional<Georeference> georeference;
};

// `plan_path` with its extension replaced by `.yaml`.
std::string sidecarPathFor(const std::string& plan_path);
// The sidecar of `plan_path` when the file exists, else an empty PlanSidecar.
PlanSidecar loadSidecarFor(const std::string& plan_path);
PlanSidecar loadPlanSidecar(const std::string& yaml_path);
PlanSidecar parsePlanSidecar(const std::string& yaml_text, const std::string& source_name);

// Metres per unit for a unit name (m, dm, cm, mm, in, ft); Error naming `source` otherwise.
double unitNameToMetres(const std::string& name, const std::string& source);

}  // namespace mvp
