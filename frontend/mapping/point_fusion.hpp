#pragma once
// Fusion of duplicated map points (ORB-SLAM3's SearchAndFuse), also across cameras: the points of a new
// keyframe are projected into every camera of its neighbours, and the neighbours' points into every
// camera of the new keyframe. A point that lands on a keypoint already observing another point is the
// same landmark mapped twice (by two keyframes that did not match it, or by the front and back camera
// seeing the same wall after a turn): the one with fewer observations is merged into the other. A
// point that lands on a free keypoint gains that observation. Longer tracks tie keyframes together
// that triangulation alone would leave apart, which is what local BA needs to keep drift down.
//
// The caller holds the map's unique lock (see map.hpp).
#include <vector>

#include "core/config/config.hpp"
#include "frontend/map/map.hpp"
#include "frontend/matching/projection_matcher.hpp"

namespace mvp {

struct PointFusionParams {
  // ORB-SLAM3 Fuse: 3 px radius (times the level's scale), TH_LOW descriptor distance, no ratio test.
  ProjectionMatcherParams matcher{3.0, 50, 1.0, 60.0, 1};
  // Merge two points only when one of them lands within the matcher's radius on every keypoint that
  // observes the other. The match is found along one keyframe's rays only; across a loop the two sides
  // were mapped apart and twins on one ray can lie metres apart (far points of short baselines).
  bool consistent_merges = false;

  // Keys: matcher {radius_px, max_distance, ratio, max_view_angle_deg, level_window}, consistent_merges;
  // all optional.
  static PointFusionParams fromConfig(const ConfigNode& node);
};

struct PointFusionCounts {
  std::size_t merged = 0;        // duplicates merged into one point
  std::size_t observations_added = 0;
  std::size_t refused_inconsistent = 0;  // with consistent_merges: twins left apart
  std::vector<std::pair<MapPointId, MapPointId>> merges;  // (merged away, kept), in order
};

PointFusionCounts fuseWithNeighbours(Map& map, KeyFrameId keyframe, const std::vector<KeyFrameId>& neighbours,
                                     const Rig& rig, const PointFusionParams& params);

}  // namespace mvp
