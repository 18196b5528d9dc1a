#include "sim/door_cuts.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/raster_drawing.hpp"

namespace mvp::sim {
namespace {

constexpr double kClearance_m = 0.12;  // the opening extends this far beyond the wall on both sides
constexpr int kMaxSkew_deg = 70;       // how far off the passage the wall's normal is looked for
// A crossing this close to square keeps its path's axis, so the renders of the crossings that were square
// enough stay valid; the lintel's corners then stand at most 0.5 m x sin(10 deg) = 9 cm out of the faces.
constexpr int kKeepPassage_deg = 10;

// The run of wall cells through a point along +-a direction: its length (0 when the point is free) and
// how far its middle lies from the point along the direction.
struct Chord {
  double length = 0.0;
  double middle_offset = 0.0;
};

Chord chordThrough(const FloorPlan& plan, const Eigen::Vector2d& centre, const Eigen::Vector2d& direction,
                   double step) {
  double ends[2] = {0.0, 0.0};
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    double s = 0.0;
    while (s < 2.0) {
      const Eigen::Vector2d p = centre + sign * (s + step) * direction;
      if (!plan.isWall(p.x(), p.y())) break;
      s += step;
    }
    ends[side] = s;
  }
  return {ends[0] + ends[1], 0.5 * (ends[0] - ends[1])};
}

// A door is cut square to its wall, as real openings are, not along the walk: the replayed paths cross
// some walls well off square, and an opening cut along such a walk slanted its jambs and its lintel
// through the wall, the lintel's corners standing out of the wall's faces. The wall's normal is the
// direction of the shortest chord through the crossing; the chord lengths are quantized by the raster,
// so the middle of the directions that tie for the shortest is taken.
DoorCut squareToTheWall(const FloorPlan& plan, const DoorCut& along_passage) {
  const double step = 0.25 * plan.resolution_m;
  const auto direction = [&](int deg) {
    return Eigen::Vector2d(Eigen::Rotation2Dd(deg * M_PI / 180.0) * along_passage.axis);
  };
  std::vector<double> chords;
  double shortest = std::numeric_limits<double>::infinity();
  for (int deg = -kMaxSkew_deg; deg <= kMaxSkew_deg; ++deg) {
    chords.push_back(chordThrough(plan, along_passage.centre, direction(deg), step).length);
    shortest = std::min(shortest, chords.back());
  }
  if (!(shortest > 0.0)) return along_passage;
  int first = kMaxSkew_deg + 1, last = -kMaxSkew_deg - 1;
  for (int deg = -kMaxSkew_deg; deg <= kMaxSkew_deg; ++deg) {
    if (chords[static_cast<std::size_t>(deg + kMaxSkew_deg)] > shortest + step) continue;
    first = std::min(first, deg);
    last = std::max(last, deg);
  }
  const int normal_deg = (first + last) / 2;
  if (std::abs(normal_deg) < kKeepPassage_deg) return along_passage;
  DoorCut door = along_passage;
  door.axis = direction(normal_deg);
  const Chord across = chordThrough(plan, along_passage.centre, door.axis, step);
  door.half_depth = 0.5 * across.length;
  door.centre += across.middle_offset * door.axis;
  return door;
}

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
    const DoorCut door = squareToTheWall(*plan, {0.5 * (entry + exit), axis, 0.5 * depth, 0.5 * door_width_m});
    fillOrientedRect(plan, door.centre, door.axis, door.half_depth + kClearance_m, door.half_width, 0);
    doors.push_back(door);
    i = j + 1;
  }
  return doors;
}

}  // namespace mvp::sim
