#pragma once
// Synthetic IMU samples from a smooth trajectory: gyro = body angular rate, accel = specific force
// R^T (a - g), plus the Kalibr noise model converted to discrete time at the sample rate:
//   white noise     sigma_d = sigma_c * sqrt(rate)            (density in unit/sqrt(Hz))
//   bias random walk b_{k+1} = b_k + sigma_rw * sqrt(dt) * n_k (random walk in unit/s/sqrt(Hz))
#include <cstdint>
#include <vector>

#include "core/imu.hpp"
#include "core/imu_strapdown.hpp"
#include "sim/smooth_trajectory.hpp"

namespace mvp::sim {

struct ImuSynthesisOptions {
  ImuNoise noise;                 // continuous-time densities and rate (the rig's kalibr_imu_chain.yaml)
  double noise_scale = 1.0;       // multiplies every density (0 = noise-free, for consistency tests)
  double gravity = 9.81;          // world gravity is (0, 0, -gravity)
  ImuBias initial_bias;           // at the first sample
  bool bias_random_walk = true;
};

struct SynthesizedImu {
  std::vector<ImuSample> samples;
  std::vector<ImuBias> biases;    // the true bias of each sample
};

// Samples at t0, t0 + 1/rate, ... while <= t1 (IMU clock). Deterministic for a given seed.
SynthesizedImu synthesizeImu(const SmoothTrajectory& trajectory, double t0, double t1,
                             const ImuSynthesisOptions& options, std::uint64_t seed);

}  // namespace mvp::sim
