#pragma once
// A keyframe: one rig frame kept in the map, with the body (IMU) state, the features of every camera,
// which map point each keypoint observes, and the IMU preintegrated from the previous keyframe (the
// link the inertial factors of local BA are made of).
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/se3.hpp"
#include "core/imu_strapdown.hpp"
#include "factors/imu_preintegrator.hpp"
#include "frontend/features/camera_features.hpp"
#include "frontend/map/map_ids.hpp"

namespace mvp {

struct KeyFrame {
  KeyFrameId id = 0;
  double t = 0.0;  // IMU clock, seconds
  SE3 T_world_imu;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  ImuBias bias;
  std::vector<CameraFeatures> cameras;  // index = rig camera
  // points[c][k]: the map point keypoint k of camera c observes, if any. Kept by the Map.
  std::vector<std::vector<std::optional<MapPointId>>> points;
  std::optional<KeyFrameId> previous;
  // previous -> this; null for the first keyframe. Shared with the inertial factors, which reintegrate it
  // after a large bias change.
  std::shared_ptr<ImuPreintegrator> preintegration;
  // Step 3 of the plan integration: the corrected target and the normals of the plan walls behind it,
  // an anisotropic prior whenever the keyframe is in a later inertial BA.
  struct PlanPrior {
    SE3 target;
    std::vector<Eigen::Vector3d> normals;
    bool exterior = false;  // one of its corrections came from an exterior wall
  };
  std::optional<PlanPrior> plan_prior;

  // A motion of the world (loop, plan or BA correction): the pose and the velocity follow it.
  void move(const SE3& motion) {
    T_world_imu = motion * T_world_imu;
    velocity = motion.rotation() * velocity;
  }
  // Pose of rig camera `camera` in the world.
  SE3 T_world_cam(const SE3& T_imu_cam) const { return T_world_imu * T_imu_cam; }
  // The body state, as the IMU predicts from.
  NavState navState() const {
    NavState state;
    state.t = t;
    state.R_world_imu = T_world_imu.rotation();
    state.p_world = T_world_imu.translation();
    state.v_world = velocity;
    return state;
  }
};

}  // namespace mvp
