#pragma once
// Loads a CAD floor plan (DXF) into a FloorPlan: the wall-layer geometry (layer table from the sidecar
// YAML, else the built-in one) in metres ($INSUNITS or the sidecar's dxf_units), drawn into a wall raster
// (outlines, with the enclosed wall-thin regions filled),
// and canonical faces taken from the CAD segments themselves, each kept where exactly one side is free
// (a segment inside a wall union is no face; a lone line with free space on both sides gives both faces).
#include <string>

#include "floorplan/floor_plan.hpp"
#include "floorplan/plan_sidecar.hpp"

namespace mvp {

struct DxfPlanOptions {
  double raster_resolution_m = 0.01;  // of the wall raster drawn from the CAD
  double side_probe_m = 0.025;        // how far to each side a segment looks for free space
  double max_wall_thickness_m = 1.0;  // enclosed regions thinner than this are wall bodies, not rooms
  double min_face_length_m = 0.30;
  double arc_tolerance_m = 0.005;
  double max_extent_m = 5000.0;       // a floor larger than this means wrong units
  double min_extent_m = 0.5;          // and one smaller than this too
};

// Metres per drawing unit for a DXF $INSUNITS code; Error for codes that make no sense for a floor plan.
double insunitsToMetres(int insunits, const std::string& source);

FloorPlan loadDxfPlan(const std::string& dxf_path, const DxfPlanOptions& options = {});
// `text` is the DXF file content; `sidecar` may be empty.
FloorPlan dxfPlanFromText(const std::string& text, const std::string& source, const PlanSidecar& sidecar,
                          const DxfPlanOptions& options = {});

}  // namespace mvp
