#pragma once
// Strapdown integration of IMU samples into a navigation state (orientation, position, velocity in a
// z-up world). The same step runs forwards or backwards in time: dt is simply negative when integrating
// from a later sample to an earlier one, which lets dead reckoning fill the frames before its anchor.
#include <Eigen/Core>

#include "core/geometry/se3.hpp"
#include "core/imu.hpp"

namespace mvp {

struct NavState {
  double t = 0.0;
  Eigen::Matrix3d R_world_imu = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();

  SE3 pose() const { return SE3(R_world_imu, p_world); }
};

struct ImuBias {
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
};

// The sample linearly interpolated at time t (t may lie outside [a.t, b.t] only within rounding).
ImuSample interpolateImu(const ImuSample& a, const ImuSample& b, double t);

// Moves `state` from sample `from` (state.t == from.t) to sample `to`, midpoint rule on the gyro and the
// trapezoid rule on world acceleration. `gravity_world` is e.g. (0, 0, -9.81).
NavState propagate(const NavState& state, const ImuSample& from, const ImuSample& to, const ImuBias& bias,
                   const Eigen::Vector3d& gravity_world);

}  // namespace mvp
