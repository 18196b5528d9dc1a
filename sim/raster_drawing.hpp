#pragma once
// Drawing oriented rectangles (metres, plan frame) into a plan raster, for as-built edits and door cuts.
#include <Eigen/Core>

#include "floorplan/floor_plan.hpp"

namespace mvp::sim {

// Fills the rectangle centred at `centre`, half-length `half_along` along unit `axis` and `half_across`
// across it, with `value` (255 wall, 0 free). Returns the number of pixels that changed.
int fillOrientedRect(FloorPlan* plan, const Eigen::Vector2d& centre, const Eigen::Vector2d& axis, double half_along,
                     double half_across, unsigned char value);

}  // namespace mvp::sim
