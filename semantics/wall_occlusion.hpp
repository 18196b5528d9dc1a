#pragma once
// A wall is opaque: no point a keyframe's camera sees can lie behind it. A plane fitted across open space
// (a diagonal through the dense features of a room's corner, a plane bridging a doorway to the walls
// beyond) is seen through by the keyframe's own sight lines, and rejected.
#include <Eigen/Core>
#include <vector>

#include "core/config/config.hpp"
#include "semantics/vertical_wall_fitter.hpp"

namespace mvp {

struct WallOcclusionParams {
  bool enabled = true;
  double behind_margin_m = 0.3;       // a point counts as behind the wall this far past its plane
  double end_margin_m = 0.1;          // sight lines grazing the wall's ends do not count
  double max_see_through_ratio = 0.25;  // of the wall's inliers
  int min_see_through = 5;            // fewer crossing sight lines never reject (triangulation outliers)

  static WallOcclusionParams fromConfig(const ConfigNode& node);
};

// A camera centre and a map point it sees, world frame.
struct SightLine {
  Eigen::Vector3d camera_w;
  Eigen::Vector3d point_w;
};

// Sight lines that pass through the wall's segment (within its extent and height) to a point behind it.
std::size_t seeThroughCount(const FittedWall& wall, const std::vector<SightLine>& sight_lines,
                            const WallOcclusionParams& params);
bool isSeenThrough(const FittedWall& wall, const std::vector<SightLine>& sight_lines, const WallOcclusionParams& params);

}  // namespace mvp
