#include "frontend/inertial/inertial_alignment.hpp"

#include "core/error.hpp"

namespace mvp {
SE3 alignedPose(const SE3& T_visual_imu, const InertialInitResult& result, const Eigen::Vector3d& lever) {
  const Eigen::Matrix3d R = result.R_world_visual * T_visual_imu.rotation();
  const Eigen::Vector3d centre =
      result.R_world_visual * (result.scale * (T_visual_imu.translation() + T_visual_imu.rotation() * lever));
  return SE3(R, centre - R * lever);
}

void alignMapToInertial(Map& map, const std::vector<KeyFrameId>& window, const std::vector<KeyFrameId>& newer,
                        const InertialInitResult& result, const Eigen::Vector3d& lever) {
  if (window.size() != result.velocities_visual.size()) {
    throw Error("inertial alignment", "", "the window has " + std::to_string(window.size()) + " keyframes, the MAP " +
                                              std::to_string(result.velocities_visual.size()) + " velocities");
  }
  for (std::size_t k = 0; k < window.size(); ++k) {
    KeyFrame& kf = map.keyFrame(window[k]);
    kf.T_world_imu = alignedPose(kf.T_world_imu, result, lever);
    kf.velocity = result.R_world_visual * result.velocities_visual[k];
    kf.bias = result.bias;
    if (kf.preintegration) kf.preintegration->reintegrate(result.bias);
  }
  // A keyframe still waiting for local mapping has tracking's pose alone; one tracked on a failing frame
  // (demo_dark, threaded: 23 map units from its predecessor 0.27 s before) would enter the full BA
  // that follows metres off and wreck it. Over a fraction of a second the IMU is centimetre-good.
  for (const KeyFrameId id : newer) {
    KeyFrame& kf = map.keyFrame(id);
    kf.bias = result.bias;
    if (!kf.previous || !kf.preintegration) {  // no IMU link to predict along: aligned as tracked
      kf.T_world_imu = alignedPose(kf.T_world_imu, result, lever);
      kf.velocity = result.R_world_visual * (result.scale * kf.velocity);
      continue;
    }
    const KeyFrame& previous = map.keyFrame(*kf.previous);
    kf.preintegration->reintegrate(result.bias);
    const NavState predicted = kf.preintegration->predict(previous.navState(), previous.bias);
    kf.T_world_imu = SE3(predicted.R_world_imu, predicted.p_world);
    kf.velocity = predicted.v_world;
  }
  for (const auto& [id, point] : map.mapPoints()) {
    map.mapPoint(id).position = result.R_world_visual * (result.scale * point.position);
  }
}

}  // namespace mvp
