#pragma once
// Keeps the parts of faces whose normal side is free space in a raster (after registration, the plan
// raster says where a camera can be): CAD outlines left open make faces whose side cannot be told from the
// CAD alone, and this settles them.
#include <vector>

#include "floorplan/floor_plan.hpp"

namespace mvp {

// Pieces of `faces` (each sampled every raster pixel) whose point `probe_m` along the normal is free in
// `raster`, unnumbered and not merged: run canonicalizeFaces on the result.
std::vector<WallFace> keepFreeSidePieces(const std::vector<WallFace>& faces, const FloorPlan& raster, double probe_m = 0.04);

}  // namespace mvp
