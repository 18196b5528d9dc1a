#pragma once
// Matching by projection: each map point is projected with the camera model into one camera of the rig
// at a predicted body pose, and the keypoints within a radius of the predicted pixel (at the pyramid
// levels its distance predicts) compete by Hamming distance. Works for any ray the model accepts, so
// points up to the lens's ~100 degrees off-axis are searched like central ones.
#include <vector>

#include "core/config/config.hpp"
#include "core/rig.hpp"
#include "frontend/features/camera_features.hpp"
#include "frontend/map/map_point.hpp"

namespace mvp {

struct ProjectionMatcherParams {
  double radius_px = 4.0;       // search radius at level 0, grows with the predicted level's scale
  int max_distance = 100;       // ORB-SLAM3 TH_HIGH
  double ratio = 0.8;           // best / second best (ORB-SLAM3 local-map search)
  double max_view_angle_deg = 60.0;  // between the point's mean viewing direction and this ray
  int level_window = 1;         // levels searched on each side of the predicted one

  // Keys: radius_px, max_distance, ratio, max_view_angle_deg, level_window (all optional, `defaults`
  // when absent).
  static ProjectionMatcherParams fromConfig(const ConfigNode& node, const ProjectionMatcherParams& defaults);
  static ProjectionMatcherParams fromConfig(const ConfigNode& node) { return fromConfig(node, ProjectionMatcherParams{}); }
};

struct ProjectionMatch {
  std::size_t point = 0;  // index into the points given
  int keypoint = 0;
  int distance = 0;       // Hamming
};

struct ProjectionStats {
  std::size_t in_view = 0;  // points that project into the camera's valid image within their scale range
  std::size_t matched = 0;
};

// Every keypoint is matched at most once (to its closest point); `taken` marks keypoints that already
// have a point (they are skipped). `stats` is optional.
std::vector<ProjectionMatch> matchByProjection(const std::vector<const MapPoint*>& points, const CameraFeatures& features,
                                               const RigCamera& camera, const SE3& T_world_imu,
                                               const ProjectionMatcherParams& params,
                                               const std::vector<bool>* taken = nullptr,
                                               ProjectionStats* stats = nullptr);

// Whether a point at `p_world` projects into the camera's valid image, and where.
bool projectIntoCamera(const RigCamera& camera, const SE3& T_cam_world, const Eigen::Vector3d& p_world,
                       Eigen::Vector2d* uv);

}  // namespace mvp
