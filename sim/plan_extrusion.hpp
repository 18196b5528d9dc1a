#pragma once
// Extrudes the walls of a plan raster into vertical quads between floor and ceiling: every straight run
// of every wall contour becomes one WallRun and a quad facing its free side. Small compact blobs are
// columns. Adds the floor and ceiling slabs over the raster's extent.
#include <cstdint>

#include "floorplan/floor_plan.hpp"
#include "sim/site_model.hpp"

namespace mvp::sim {

// `plan.walls` is the as-built occupancy (255 = wall). Contours are simplified to `tolerance_m`.
void extrudePlanWalls(const FloorPlan& plan, double floor_z, double ceiling_z, std::uint64_t seed, SiteModel* model,
                      double tolerance_m = 0.015);
void addFloorAndCeiling(const FloorPlan& plan, double floor_z, double ceiling_z, SiteModel* model);

}  // namespace mvp::sim
