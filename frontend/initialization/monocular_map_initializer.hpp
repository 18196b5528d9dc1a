#pragma once
// The first map from two rig frames seen by one camera: window matching with the gyro's rotation,
// two-view relative pose and triangulation on bearings, then two keyframes and their points in the map.
// Scale: the camera's baseline between the two frames is 1 (two_view_initializer's convention) until
// inertial initialization makes the map metric; the body poses are the camera poses composed with the
// calibrated T_imu_cam, whose metric lever arm is therefore slightly off scale until then.
//
// The caller holds the map's unique lock (see map.hpp).
#include <string>
#include <vector>

#include "frontend/initialization/two_view_initializer.hpp"
#include "frontend/map/map.hpp"
#include "frontend/matching/two_view_matcher.hpp"

namespace mvp {

// How the two views' relative pose is found: `two_view` is the standard five-point RANSAC on the
// matches; `gyro_two_view` takes the rotation from the gyro and fits only the translation direction
// (two-point RANSAC), the paper's fallback for starts at rest or turning.
enum class TwoViewStrategy { kStandard, kGyroAided };
const char* strategyName(TwoViewStrategy strategy);

struct MonocularMapInitializerParams {
  int camera = 0;  // the rig camera that initializes
  WindowMatcherParams matcher;
  TwoViewInitializerParams two_view;
  // Tried in this order on each frame pair; the first that succeeds builds the map.
  std::vector<TwoViewStrategy> strategies{TwoViewStrategy::kStandard};
  // `cross_camera_seed` first in the YAML list: every frame is tried alone first, by the cross-camera
  // metric seeding (cross_camera_seeding.hpp; the SLAM runs it), before the pair strategies.
  bool seed_across_cameras = false;

  // Keys: camera, matcher {..}, two_view {..}, strategies [cross_camera_seed, two_view | gyro_two_view,
  // ...]; all optional (the SLAM reads `seeding {..}` beside them).
  static MonocularMapInitializerParams fromConfig(const ConfigNode& node);
};

struct RigFrame {
  double t = 0.0;                       // IMU clock
  std::vector<CameraFeatures> cameras;  // index = rig camera
};

struct MonocularMapInitResult {
  bool success = false;
  std::string failure;
  KeyFrameId first = 0;
  KeyFrameId second = 0;
  std::size_t matches = 0;
  std::size_t points = 0;
  TwoViewStrategy strategy = TwoViewStrategy::kStandard;  // the one that succeeded
  // The matches' median angle between view b's bearing and view a's turned by the gyro: what is left of
  // their motion once the rotation is taken out (logged; on a turn on the spot it was 0.5 deg, as on
  // some good starts, so it cannot tell the two apart).
  double parallax_after_gyro_deg = 0.0;
};

// `dR_imu` is the gyro's rotation from a to b (R_world_imu_a^T R_world_imu_b, e.g. the preintegrated
// delta R; identity without an IMU); `T_world_imu_a` anchors the first keyframe. On failure the map is
// left unchanged.
MonocularMapInitResult initializeMonocularMap(Map& map, const RigFrame& a, const RigFrame& b, const Rig& rig,
                                              const Eigen::Matrix3d& dR_imu, const SE3& T_world_imu_a,
                                              const MonocularMapInitializerParams& params);

}  // namespace mvp
