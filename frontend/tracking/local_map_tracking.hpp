#pragma once
// Tracking of one rig frame against the local map (Sec. III-B): every local map point is searched by
// projection in the camera that created it while it projects into that camera's valid image, and only
// when it has left that field of view in the other cameras of the rig, which re-observe it across a
// hemisphere change (turns, corridor reversals). Searching it everywhere would only add cost and
// cross-camera mismatches between similar structures, the two fisheyes barely overlapping. The matches
// of all cameras then constrain one body pose in the motion-only optimization. As in ORB-SLAM3, a coarse
// search around the predicted pose (motion model or IMU) is optimized first, then the points are
// searched again with the fine radius at the optimized pose and optimized once more.
//
// The caller holds the map's shared lock for the duration of the call (see map.hpp).
#include <optional>
#include <vector>

#include "frontend/map/map.hpp"
#include "frontend/matching/projection_matcher.hpp"
#include "frontend/tracking/pose_optimizer.hpp"

namespace mvp {

struct LocalMapTrackingParams {
  ProjectionMatcherParams matcher;
  PoseOptimizerParams optimizer;
  int min_inliers = 30;  // ORB-SLAM3's threshold for a tracked frame
  double coarse_radius_px = 15.0;  // ORB-SLAM3's monocular motion-model search (th = 15)

  // Keys: matcher {..} (its radius_px is the fine search), optimizer {..}, min_inliers,
  // coarse_radius_px; all optional.
  static LocalMapTrackingParams fromConfig(const ConfigNode& node);
};

struct LocalMapTrackingResult {
  bool tracked = false;  // at least min_inliers inliers after optimization
  SE3 T_world_imu;
  // points[c][k]: the map point keypoint k of camera c matched (inliers only).
  std::vector<std::vector<std::optional<MapPointId>>> points;
  std::size_t matches = 0;  // of the last search
  std::size_t inliers = 0;
  std::size_t searched_in_other_camera = 0;  // points searched outside their creating camera
};

// `frame[c]` are the features of rig camera c; `local_points` the ids to search (unknown ids are an
// error). Throws mvp::Error when the frame's camera count differs from the rig's.
// `prior`, when given, constrains the pose in both optimizations (see PosePrior).
LocalMapTrackingResult trackLocalMap(const Map& map, const std::vector<MapPointId>& local_points,
                                     const std::vector<CameraFeatures>& frame, const Rig& rig, const SE3& predicted,
                                     const LocalMapTrackingParams& params,
                                     const std::optional<PosePrior>& prior = std::nullopt);

}  // namespace mvp
