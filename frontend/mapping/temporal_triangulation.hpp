#pragma once
// New map points from two keyframes, each camera of the rig on its own (Sec. III-B: "each camera
// populates the map on its own, back-camera points being triangulated temporally between keyframes with
// the rig motion as baseline"). For every camera, keypoints of the two keyframes that observe no point
// yet are matched along epipolar planes of the cameras' relative pose, triangulated with cheirality,
// parallax and ray-error checks, and inserted with the first keyframe's observation as reference (so the
// point's creating camera is that camera).
//
// The caller holds the map's unique lock (see map.hpp).
#include "frontend/map/map.hpp"
#include "frontend/matching/two_view_matcher.hpp"

namespace mvp {

struct TemporalTriangulationParams {
  EpipolarMatcherParams matcher;
  double min_parallax_deg = 1.0;   // ORB-SLAM3 (cos parallax < 0.9998 is ~1.1 degrees)
  double max_ray_error_deg = 0.5;  // ours: ~2 px at the demo's 232 px/rad, per view and level 0
  double min_baseline_m = 0.02;    // ours: below this the keyframes are not a baseline

  // Keys: matcher {..}, min_parallax_deg, max_ray_error_deg, min_baseline_m; all optional.
  static TemporalTriangulationParams fromConfig(const ConfigNode& node);
};

struct TriangulationCounts {
  std::size_t matched = 0;
  std::size_t created = 0;
  std::vector<std::size_t> created_per_camera;
};

TriangulationCounts triangulateBetweenKeyFrames(Map& map, KeyFrameId a, KeyFrameId b, const Rig& rig,
                                                const TemporalTriangulationParams& params);

}  // namespace mvp
