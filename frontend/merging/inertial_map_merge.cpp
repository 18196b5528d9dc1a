#include "frontend/merging/inertial_map_merge.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace mvp {

NavState deadReckonTo(const NavState& last, const ImuBias& bias, const std::vector<ImuSample>& samples, double t,
                      const Eigen::Vector3d& gravity_world) {
  if (t < last.t) throw Error("inertial map merging", "", "the new map starts before the old one ends");
  if (samples.size() < 2 || samples.front().t > last.t || samples.back().t < t) {
    throw Error("inertial map merging", "", "the IMU samples do not cover the lost interval");
  }
  // The first sample at or after last.t, and the interpolated sample at last.t before it.
  auto next = std::upper_bound(samples.begin(), samples.end(), last.t,
                               [](double time, const ImuSample& s) { return time < s.t; });
  ImuSample at = interpolateImu(*(next - 1), next == samples.end() ? *(next - 1) : *next, last.t);
  NavState state = last;
  for (; next != samples.end() && next->t < t; ++next) {
    state = propagate(state, at, *next, bias, gravity_world);
    at = *next;
  }
  if (state.t < t) {
    const ImuSample end = next == samples.end() ? at : interpolateImu(at, *next, t);
    state = propagate(state, at, end, bias, gravity_world);
  }
  return state;
}

Pose4Dof inertialMergeTransform(const NavState& last_in_old, const ImuBias& bias, const std::vector<ImuSample>& samples,
                                const SE3& first_in_new, double t_first, const Eigen::Vector3d& gravity_world) {
  return mergeTransform(deadReckonTo(last_in_old, bias, samples, t_first, gravity_world), first_in_new);
}

Pose4Dof mergeTransform(const NavState& predicted_in_old, const SE3& first_in_new) {
  return placeTransform(predicted_in_old.pose(), first_in_new);
}

Pose4Dof placeTransform(const SE3& in_old, const SE3& in_new) {
  Pose4Dof transform;
  transform.yaw = wrapAngle(yawOf(in_old.rotation()) - yawOf(in_new.rotation()));
  transform.t = in_old.translation() - rotationFromYaw(transform.yaw) * in_new.translation();
  return transform;
}

void moveMapRigidly(Map& map, const Pose4Dof& transform) {
  const Eigen::Matrix3d R = rotationFromYaw(transform.yaw);
  for (const auto& [id, entry] : map.keyFrames()) {
    KeyFrame& kf = map.keyFrame(id);
    kf.T_world_imu = applyCorrection(transform, kf.T_world_imu);
    kf.velocity = R * kf.velocity;
    if (kf.plan_prior) {
      kf.plan_prior->target = applyCorrection(transform, kf.plan_prior->target);
      for (Eigen::Vector3d& normal : kf.plan_prior->normals) normal = R * normal;
    }
  }
  for (const auto& [id, entry] : map.mapPoints()) {
    MapPoint& point = map.mapPoint(id);
    point.position = R * point.position + transform.t;
    point.normal = R * point.normal;
  }
}

}  // namespace mvp
