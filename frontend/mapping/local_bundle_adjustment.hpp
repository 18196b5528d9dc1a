#pragma once
// Visual local bundle adjustment through the backend: the poses of a window of keyframes and every point
// they observe are optimized; the other keyframes that observe those points take part with fixed poses
// (they hold the gauge, and the scale of a map not yet inertial). Reprojection factors for every
// observation in every rig camera (pose X(kf) * T_imu_cam), Huber loss; afterwards observations with a
// chi-square above the threshold (or whose point no longer projects) are removed from the map.
//
// The caller holds the map's unique lock. (The thread-safety plan's copy / solve unlocked / write back
// split is the next step once local mapping runs in its own thread; see docs/frontend.md.)
#include <vector>

#include "core/config/config.hpp"
#include "frontend/map/map.hpp"

namespace mvp {

struct LocalBundleAdjustmentParams {
  double pixel_sigma = 1.0;       // at level 0 (ORB-SLAM3)
  double chi2_threshold = 5.991;  // ORB-SLAM3, 2 DoF at 95 %
  int max_iterations = 10;        // ORB-SLAM3 monocular local BA

  // Keys: pixel_sigma, chi2_threshold, max_iterations; all optional.
  static LocalBundleAdjustmentParams fromConfig(const ConfigNode& node);
};

struct LocalBundleAdjustmentSummary {
  std::size_t keyframes_optimized = 0;
  std::size_t keyframes_fixed = 0;
  std::size_t points = 0;
  std::size_t observations = 0;
  std::size_t observations_removed = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

// Throws mvp::Error for a window keyframe that is not in the map, or when nothing holds the gauge (no
// keyframe outside the window observes the window's points and the window has fewer than two keyframes).
LocalBundleAdjustmentSummary localBundleAdjustment(Map& map, const std::vector<KeyFrameId>& window, const Rig& rig,
                                                   const LocalBundleAdjustmentParams& params);

}  // namespace mvp
