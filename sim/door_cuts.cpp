#include "sim/door_cuts.hpp"

#include <cmath>

#include "sim/raster_drawing.hpp"

namespace mvp::sim {
namespace {

constexpr double kClearance_m = 0.12;  // the opening extends this far beyond the wall on both sides

}  // namespace

std::vector<DoorCut> cutDoors(const std::vector<Eigen::Vector2d>& path, double door_width_m, FloorPlan* plan) {
  std::vector<DoorCut> doors;
  if (path.size() < 2 || !plan->hasRaster()) return doors;
  // Dense resampling: a crossing of a 5 cm wall must not fall between two samples.
  const double step = 0.5 * plan->resolution_m;
  std::vector<Eigen::Vector2d> dense;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double length = (path[i + 1] - path[i]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 0; k < n; ++k) dense.push_back(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n));
  }
  dense.push_back(path.back());

  std::size_t i = 0;
  while (i < dense.size()) {
    if (!plan->isWall(dense[i].x(), dense[i].y())) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < dense.size() && plan->isWall(dense[j + 1].x(), dense[j + 1].y())) ++j;
    const Eigen::Vector2d entry = dense[i > 0 ? i - 1 : i];
    const Eigen::Vector2d exit = dense[std::min(j + 1, dense.size() - 1)];
    Eigen::Vector2d axis = exit - entry;
    // Standing inside a wall (a degenerate crossing) still needs an opening: use the local path direction.
    if (axis.norm() < 1e-6) axis = dense[std::min(j + 1, dense.size() - 1)] - dense[i > 0 ? i - 1 : 0];
    if (axis.norm() < 1e-6) axis = Eigen::Vector2d::UnitX();
    const double depth = (exit - entry).norm();
    axis.normalize();
    DoorCut door{0.5 * (entry + exit), axis, 0.5 * depth, 0.5 * door_width_m};
    fillOrientedRect(plan, door.centre, axis, door.half_depth + kClearance_m, door.half_width, 0);
    doors.push_back(door);
    i = j + 1;
  }
  return doors;
}

}  // namespace mvp::sim
