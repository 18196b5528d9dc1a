#pragma once
// Doors where the camera path crosses a wall: the Hilti plans draw no doors and the real runs walk
// through 3 to 14 planned walls, so a replay would otherwise pass through (and see inside) walls. Each
// crossing gets a door-sized opening cut into the as-built raster, square to the wall, plus a lintel above
// the door height.
#include <Eigen/Core>
#include <vector>

#include "floorplan/floor_plan.hpp"

namespace mvp::sim {

struct DoorCut {
  Eigen::Vector2d centre;
  Eigen::Vector2d axis;     // unit, through the opening: the wall's normal (the passage's, crossed square)
  double half_depth = 0;    // half the wall thickness along the axis
  double half_width = 0;
};

// `path` is the camera path in the plan (xy), in order. Cuts openings `door_width_m` wide.
std::vector<DoorCut> cutDoors(const std::vector<Eigen::Vector2d>& path, double door_width_m, FloorPlan* plan);

}  // namespace mvp::sim
