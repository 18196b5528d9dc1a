#include "core/imu_strapdown.hpp"

#include "core/geometry/so3.hpp"

namespace mvp {

ImuSample interpolateImu(const ImuSample& a, const ImuSample& b, double t) {
  const double span = b.t - a.t;
  const double alpha = span != 0.0 ? (t - a.t) / span : 0.0;
  ImuSample sample;
  sample.t = t;
  sample.gyro = (1.0 - alpha) * a.gyro + alpha * b.gyro;
  sample.accel = (1.0 - alpha) * a.accel + alpha * b.accel;
  return sample;
}

NavState propagate(const NavState& state, const ImuSample& from, const ImuSample& to, const ImuBias& bias,
                   const Eigen::Vector3d& gravity_world) {
  const double dt = to.t - from.t;
  const Eigen::Vector3d omega = 0.5 * (from.gyro + to.gyro) - bias.gyro;
  NavState next;
  next.t = to.t;
  next.R_world_imu = so3::orthonormalize(state.R_world_imu * so3::exp(omega * dt));
  const Eigen::Vector3d a_world = 0.5 * (state.R_world_imu * (from.accel - bias.accel) +
                                         next.R_world_imu * (to.accel - bias.accel)) +
                                  gravity_world;
  next.p_world = state.p_world + state.v_world * dt + 0.5 * a_world * dt * dt;
  next.v_world = state.v_world + a_world * dt;
  return next;
}

}  // namespace mvp
