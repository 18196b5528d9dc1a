// Cost of one strapdown step (1 kHz IMU: a sequence of 200 s is 200000 of them).
#include <benchmark/benchmark.h>

#include "core/imu_strapdown.hpp"

namespace {

void BM_StrapdownStep(benchmark::State& state) {
  mvp::NavState nav;
  mvp::ImuSample a, b;
  a.gyro = Eigen::Vector3d(0.1, -0.2, 0.3);
  a.accel = Eigen::Vector3d(0.2, 0.1, 9.8);
  b = a;
  b.t = 0.001;
  const mvp::ImuBias bias;
  const Eigen::Vector3d gravity(0, 0, -9.81);
  for (auto _ : state) {
    nav.t = 0.0;
    benchmark::DoNotOptimize(nav = mvp::propagate(nav, a, b, bias, gravity));
  }
}
BENCHMARK(BM_StrapdownStep);

}  // namespace
