#pragma once
// Walls do not pass through each other: they meet at corners and T-junctions, at the end of one of them.
// A fit that crosses a better-supported wall well inside both extents (an X) is a plane through the
// features of two structures: a diagonal from a door jamb to a room's corner, depth-smeared points
// fanning out through a doorway. Of the two, the wall with fewer inliers is not a wall.
#include <Eigen/Core>

#include "core/config/config.hpp"

namespace mvp {

struct WallCrossingParams {
  bool enabled = true;
  // The crossing must lie this far inside both segments: a T-junction or a corner, with the drift
  // between two passes, ends within it.
  double end_margin_m = 0.3;
  // Flatter crossings are two fits of one wall; those lie within the tracker's 5 deg, while the
  // diagonals through a room's corner that cross a wall run 15-20 deg off it.
  double min_angle_deg = 10.0;

  static WallCrossingParams fromConfig(const ConfigNode& node);
};

// True when the segments a0-a1 and b0-b1 (horizontal) cross at least min_angle_deg apart, at a point
// more than end_margin_m from each of the four ends.
bool segmentsCross(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                   const Eigen::Vector2d& b1, const WallCrossingParams& params);

}  // namespace mvp
