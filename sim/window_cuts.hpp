#pragma once
// Facade windows of the 3D site: openings through the exterior walls between sill and head height, so
// the cameras see outside. The plan keeps them closed (as the masks_with_windows plans and the wall ground
// truth do); only the raster the walls are extruded from is cut, and a sill and a lintel close the
// opening below and above.
#include <vector>

#include "floorplan/floor_plan.hpp"
#include "sim/scenario.hpp"
#include "sim/site_generator.hpp"
#include "sim/site_model.hpp"

namespace mvp::sim {

// `plan` with every window rectangle cleared from its wall raster.
FloorPlan cutWindows(const FloorPlan& plan, const std::vector<PlanRectangle>& windows);

// Sill (floor to sill height) and lintel (head height to ceiling) blocks filling each opening.
void addSillsAndLintels(const std::vector<PlanRectangle>& windows, const BuildingParams& building, SiteModel* model);

}  // namespace mvp::sim
