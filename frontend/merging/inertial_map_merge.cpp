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
  const NavState predicted = deadReckonTo(last_in_old, bias, samples, t_first, gravity_world);
  Pose4Dof transform;
  transform.yaw = wrapAngle(yawOf(predicted.R_world_imu) - yawOf(first_in_new.rotation()));
  transform.t = predicted.p_world - rotationFromYaw(transform.yaw) * first_in_new.translation();
  return transform;
}

}  // namespace mvp
