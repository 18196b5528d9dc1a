#pragma once
// A level device walking along x at 1 m/s between rests, easing in and out of each over a second, and
// bouncing 2 cm twice a metre (so a walk at constant speed is not rest); 1 kHz samples with the white
// noise of the Hilti IMU's densities. The rests are [-inf, first_rest_end] and `pauses` [from, to].
#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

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

struct WalkWithRests {
  double first_rest_end = 2.0;
  std::vector<std::pair<double, double>> pauses;

  // Speed and its rate at t: the slowest of the profiles around each rest.
  std::pair<double, double> speed(double t) const {
    constexpr double kPi = std::numbers::pi;
    std::pair<double, double> slowest{1.0, 0.0};
    const auto consider = [&](double v, double a) {
      if (v < slowest.first) slowest = {v, a};
    };
    const auto rampUp = [&](double from) {  // from rest at `from` to 1 m/s a second later
      if (t <= from) consider(0.0, 0.0);
      else if (t < from + 1.0) consider(0.5 * (1.0 - std::cos(kPi * (t - from))), 0.5 * kPi * std::sin(kPi * (t - from)));
    };
    rampUp(first_rest_end);
    for (const auto& [from, to] : pauses) {
      if (t >= from - 1.0 && t < from) consider(0.5 * (1.0 + std::cos(kPi * (t - from + 1.0))), -0.5 * kPi * std::sin(kPi * (t - from + 1.0)));
      else if (t >= from && t <= to) consider(0.0, 0.0);
      else if (t > to) rampUp(to);
    }
    return slowest;
  }

  // The state at t, x integrated from t = 0 in steps of 0.1 ms.
  NavState stateAt(double t) const {
    constexpr double kDt = 1e-4;
    double x = 0.0;
    const int steps = static_cast<int>(std::lround(t / kDt));
    for (int k = 0; k < steps; ++k) x += 0.5 * kDt * (speed(k * kDt).first + speed((k + 1) * kDt).first);
    return stateAtDistance(t, x, nullptr);
  }

  // The state at t when the walk has covered x; the acceleration too.
  NavState stateAtDistance(double t, double x, Eigen::Vector3d* accel) const {
    constexpr double kBounce = 0.02, kPerMetre = 2.0 * std::numbers::pi * 2.0;
    const auto [v, a] = speed(t);
    NavState state;
    state.t = t;
    state.p_world = Eigen::Vector3d(x, 0.0, 0.5 * kBounce * (1.0 - std::cos(kPerMetre * x)));
    state.v_world = Eigen::Vector3d(v, 0.0, 0.5 * kBounce * kPerMetre * std::sin(kPerMetre * x) * v);
    if (accel) {
      *accel = Eigen::Vector3d(a, 0.0,
                               0.5 * kBounce * (kPerMetre * kPerMetre * std::cos(kPerMetre * x) * v * v +
                                                kPerMetre * std::sin(kPerMetre * x) * a));
    }
    return state;
  }

  ImuBuffer buffer(double t1, const PreintegrationParams& noise, unsigned seed = 1) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    const double gyro_sigma = noise.gyro_noise_density * std::sqrt(1000.0);
    const double accel_sigma = noise.accel_noise_density * std::sqrt(1000.0);
    ImuBuffer imu;
    double x = 0.0;
    for (int k = 0; k <= static_cast<int>(t1 * 1000.0); ++k) {
      ImuSample sample;
      sample.t = k / 1000.0;
      if (k > 0) x += 0.5e-3 * (speed(sample.t - 1e-3).first + speed(sample.t).first);
      Eigen::Vector3d a;
      stateAtDistance(sample.t, x, &a);
      sample.gyro = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * gyro_sigma;
      sample.accel = a - noise.gravity + Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * accel_sigma;
      imu.push(sample);
    }
    return imu;
  }
};

}  // namespace mvp::test
