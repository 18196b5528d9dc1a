// The synthetic visual-inertial bundle adjustment of tests/backend (50 keyframes, 2000 points, two
// fisheye cameras, IMU between keyframes) solved from its noisy start.
#include <benchmark/benchmark.h>

#include "backend/optimizer.hpp"
#include "tests/backend/synthetic_ba_problem.hpp"

namespace {

void BM_SyntheticBundleAdjustment_50kf_2000pts(benchmark::State& state) {
  mvp::test::SyntheticBundleAdjustment ba = mvp::test::makeSyntheticBundleAdjustment(50, 2000);
  mvp::OptimizerOptions options;
  options.linear_solver = ceres::SPARSE_SCHUR;
  options.max_iterations = 100;
  options.threads = 2;
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    mvp::Values values = ba.start;
    state.ResumeTiming();
    mvp::Optimizer optimizer(options);
    iterations = optimizer.optimize(ba.graph, values).iterations;
  }
  state.counters["solver_iterations"] = iterations;
  state.counters["observations"] = static_cast<double>(ba.observations);
}
BENCHMARK(BM_SyntheticBundleAdjustment_50kf_2000pts)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
