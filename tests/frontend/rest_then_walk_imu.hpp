#pragma once
// A level device at rest for `rest_s`, then walking along x: the speed eases up to 1 m/s over a second
// while the body bounces 2 cm at 2 Hz; 1 kHz samples with the white noise of the Hilti IMU's densities.
#include <cmath>
#include <numbers>
#include <random>

#include "core/imu_strapdown.hpp"
#include "factors/imu_preintegrator.hpp"
#include "frontend/slam/imu_buffer.hpp"

namespace mvp::test {

inline PreintegrationParams hiltiImuNoise() {
  PreintegrationParams params;
  params.gyro_noise_density = 4.7e-4;
  params.accel_noise_density = 2.86e-3;
  return params;
}

struct RestThenWalk {
  double rest_s = 2.0;

  // Position, velocity and acceleration of the walk at time t (world = IMU axes, level).
  void at(double t, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a) const {
    constexpr double kPi = std::numbers::pi, kBounce = 0.02, kStepHz = 2.0;
    const double s = std::max(0.0, t - rest_s), w = 2.0 * kPi * kStepHz;
    const double ramp = std::min(s, 1.0);
    // speed 0.5 (1 - cos(pi ramp)) over the first second, 1 m/s after
    const double x = 0.5 * (ramp - std::sin(kPi * ramp) / kPi) + std::max(0.0, s - 1.0);
    const double vx = s < 1.0 ? 0.5 * (1.0 - std::cos(kPi * ramp)) : 1.0;
    const double ax = s < 1.0 && s > 0.0 ? 0.5 * kPi * std::sin(kPi * ramp) : 0.0;
    // the bounce starts at zero velocity: (1 - cos) rather than sin
    *p = Eigen::Vector3d(x, 0.0, 0.5 * kBounce * (1.0 - std::cos(w * s)));
    *v = Eigen::Vector3d(vx, 0.0, 0.5 * kBounce * w * std::sin(w * s));
    *a = Eigen::Vector3d(ax, 0.0, s > 0.0 ? 0.5 * kBounce * w * w * std::cos(w * s) : 0.0);
  }

  NavState stateAt(double t) const {
    NavState state;
    state.t = t;
    Eigen::Vector3d a;
    at(t, &state.p_world, &state.v_world, &a);
    return state;
  }

  ImuBuffer buffer(double t1, const PreintegrationParams& noise, unsigned seed = 1) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    const double gyro_sigma = noise.gyro_noise_density * std::sqrt(1000.0);
    const double accel_sigma = noise.accel_noise_density * std::sqrt(1000.0);
    ImuBuffer imu;
    for (int k = 0; k <= static_cast<int>(t1 * 1000.0); ++k) {
      const double t = k / 1000.0;
      Eigen::Vector3d p, v, a;
      at(t, &p, &v, &a);
      ImuSample sample;
      sample.t = t;
      sample.gyro = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * gyro_sigma;
      sample.accel = a - noise.gravity + Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * accel_sigma;
      imu.push(sample);
    }
    return imu;
  }
};

}  // namespace mvp::test
