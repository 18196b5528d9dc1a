#include "semantics/wall_occlusion.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {

WallOcclusionParams WallOcclusionParams::fromConfig(const ConfigNode& node) {
  WallOcclusionParams p;
  p.enabled = node.get<bool>("enabled", p.enabled);
  p.behind_margin_m = node.getInRange<double>("behind_margin_m", p.behind_margin_m, 0.0, 100.0);
  p.end_margin_m = node.getInRange<double>("end_margin_m", p.end_margin_m, 0.0, 100.0);
  p.max_see_through_ratio = node.getInRange<double>("max_see_through_ratio", p.max_see_through_ratio, 0.0, 1000.0);
  p.min_see_through = node.getInRange<int>("min_see_through", p.min_see_through, 0, 1000000);
  return p;
}

std::size_t seeThroughCount(const FittedWall& wall, const std::vector<SightLine>& sight_lines,
                            const WallOcclusionParams& params) {
  const Eigen::Vector3d n = wall.plane.normal();
  const Eigen::Vector2d along(-n.y(), n.x());
  const double a0 = std::min(along.dot(wall.p0), along.dot(wall.p1)) + params.end_margin_m;
  const double a1 = std::max(along.dot(wall.p0), along.dot(wall.p1)) - params.end_margin_m;
  std::size_t count = 0;
  for (const SightLine& s : sight_lines) {
    const double from = wall.plane.signedDistance(s.camera_w);
    const double to = wall.plane.signedDistance(s.point_w);
    // The camera on one side, the point well past the plane on the other.
    if (from * to >= 0.0 || std::abs(to) < params.behind_margin_m) continue;
    const Eigen::Vector3d crossing = s.camera_w + (from / (from - to)) * (s.point_w - s.camera_w);
    const double a = along.dot(crossing.head<2>());
    if (a < a0 || a > a1 || crossing.z() < wall.z_min || crossing.z() > wall.z_max) continue;
    ++count;
  }
  return count;
}

bool isSeenThrough(const FittedWall& wall, const std::vector<SightLine>& sight_lines, const WallOcclusionParams& params) {
  if (!params.enabled) return false;
  const double limit = std::max(static_cast<double>(params.min_see_through),
                                params.max_see_through_ratio * static_cast<double>(wall.inliers.size()));
  return static_cast<double>(seeThroughCount(wall, sight_lines, params)) >= limit;
}

}  // namespace mvp
