#pragma once
// Relocalization inside the current map when tracking is lost (Sec. III-B, ORB-SLAM3's Relocalization
// on a multi-camera rig): the features of every camera are matched by descriptor to the candidate map
// points (the caller's choice, e.g. the points of the keyframes near the IMU's guess), the body pose is
// found from those 2D-3D matches on bearings by OpenGV's non-central absolute pose (gp3p) in RANSAC, so
// matches of both fisheyes constrain one pose, and the pose is then refined by local-map tracking from
// it. Without place recognition (a vocabulary comes with loop closure) the candidate set replaces the
// keyframe database query.
//
// The caller holds the map's shared lock for the duration of the call (see map.hpp).
#include <string>
#include <vector>

#include "frontend/map/map.hpp"
#include "frontend/tracking/local_map_tracking.hpp"

namespace mvp {

struct RelocalizationParams {
  int max_descriptor_distance = 50;  // ORB-SLAM's TH_LOW
  double ratio = 0.75;               // best / second best, ORB-SLAM3's relocalization matcher
  int min_matches = 15;              // ORB-SLAM3: fewer matches do not start a RANSAC
  double inlier_angle_deg = 0.5;     // between a bearing and its point's direction (~2 px at half resolution)
  int ransac_iterations = 300;       // ORB-SLAM3's MLPnP solver: 300 iterations
  int min_ransac_inliers = 10;       // ORB-SLAM3: a candidate pose needs 10 inliers before refinement

  // Keys: max_descriptor_distance, ratio, min_matches, inlier_angle_deg, ransac_iterations,
  // min_ransac_inliers; all optional.
  static RelocalizationParams fromConfig(const ConfigNode& node);
};

struct RelocalizationResult {
  bool success = false;
  std::string failure;
  std::size_t matches = 0;         // descriptor matches into the candidates
  std::size_t ransac_inliers = 0;
  LocalMapTrackingResult tracked;  // the refinement (its pose is the result)
};

// `frame[c]` are the features of rig camera c; `candidates` the map point ids to match (unknown ids are an
// error); `tracking` refines the pose against the same candidates.
RelocalizationResult relocalize(const Map& map, const std::vector<MapPointId>& candidates,
                                const std::vector<CameraFeatures>& frame, const Rig& rig,
                                const RelocalizationParams& params, const LocalMapTrackingParams& tracking);

}  // namespace mvp
