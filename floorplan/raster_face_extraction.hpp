#pragma once
// Wall faces from a wall occupancy raster: boundary contours of the wall pixels, split into straight runs
// (Douglas-Peucker), each run refitted by least squares and moved half a pixel onto the wall's surface,
// with its normal towards the free side. Classes are all Interior here; wall_classifier.hpp labels them.
#include <vector>

#include "floorplan/floor_plan.hpp"
#include "floorplan/raster_plan_loader.hpp"

namespace mvp {

// Faces (plan frame, unnumbered, not yet merged) of the wall raster of `plan`.
std::vector<WallFace> extractRasterFaces(const FloorPlan& plan, const RasterFaceOptions& options);

}  // namespace mvp
