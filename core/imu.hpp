#pragma once
// IMU measurement and noise types shared by the rig, the sources and the integrators.
#include <Eigen/Core>

namespace mvp {

struct ImuSample {
  double t = 0.0;                                  // seconds, IMU clock
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  // rad/s, IMU frame
  Eigen::Vector3d accel = Eigen::Vector3d::Zero(); // m/s^2 specific force, IMU frame
};

// Continuous-time noise densities (Kalibr convention, SI units).
struct ImuNoise {
  double gyro_noise_density = 0.0;    // rad/s/sqrt(Hz)
  double gyro_random_walk = 0.0;      // rad/s^2/sqrt(Hz)
  double accel_noise_density = 0.0;   // m/s^2/sqrt(Hz)
  double accel_random_walk = 0.0;     // m/s^3/sqrt(Hz)
  double rate_hz = 0.0;
};

}  // namespace mvp
