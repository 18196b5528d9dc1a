#include "sim/imu_synthesis.hpp"

#include <cmath>
#include <random>

#include "core/error.hpp"

namespace mvp::sim {
namespace {

Eigen::Vector3d gaussian3(std::mt19937_64& rng, std::normal_distribution<double>& normal) {
  const double x = normal(rng);
  const double y = normal(rng);
  const double z = normal(rng);
  return {x, y, z};
}

}  // namespace

SynthesizedImu synthesizeImu(const SmoothTrajectory& trajectory, double t0, double t1,
                             const ImuSynthesisOptions& options, std::uint64_t seed) {
  const double rate = options.noise.rate_hz;
  if (!(rate > 0)) throw Error("imu synthesis", "", "IMU rate must be positive");
  const double dt = 1.0 / rate;
  const double s = options.noise_scale;
  const double gyro_white = s * options.noise.gyro_noise_density * std::sqrt(rate);
  const double accel_white = s * options.noise.accel_noise_density * std::sqrt(rate);
  const double gyro_walk = options.bias_random_walk ? s * options.noise.gyro_random_walk * std::sqrt(dt) : 0.0;
  const double accel_walk = options.bias_random_walk ? s * options.noise.accel_random_walk * std::sqrt(dt) : 0.0;
  const Eigen::Vector3d gravity_world(0, 0, -options.gravity);

  std::mt19937_64 rng(seed ^ 0x1b873593a5a5a5a5ULL);
  std::normal_distribution<double> normal(0.0, 1.0);
  SynthesizedImu out;
  const auto count = static_cast<std::size_t>(std::floor((t1 - t0) * rate + 1e-9)) + 1;
  out.samples.reserve(count);
  out.biases.reserve(count);
  ImuBias bias = options.initial_bias;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    const MotionState m = trajectory.state(t);
    const Eigen::Matrix3d R_imu_world = m.T_world_imu.rotation().transpose();
    ImuSample sample;
    sample.t = t;
    sample.gyro = m.omega_imu + bias.gyro + gyro_white * gaussian3(rng, normal);
    sample.accel = R_imu_world * (m.accel_world - gravity_world) + bias.accel + accel_white * gaussian3(rng, normal);
    out.samples.push_back(sample);
    out.biases.push_back(bias);
    bias.gyro += gyro_walk * gaussian3(rng, normal);
    bias.accel += accel_walk * gaussian3(rng, normal);
  }
  return out;
}

}  // namespace mvp::sim
