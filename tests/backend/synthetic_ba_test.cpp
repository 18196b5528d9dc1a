// The synthetic visual-inertial bundle adjustment converges from a noisy start to ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <vector>

#include "backend/optimizer.hpp"
#include "core/geometry/so3.hpp"
#include "tests/backend/synthetic_ba_problem.hpp"

namespace mvp {
namespace {

// Full size: 50 keyframes, 2000 points (~1 s in RelWithDebInfo). Under AddressSanitizer (the Debug CI
// run, ~20x slower) the same problem shrinks to 20 keyframes and 600 points.
// The full size of the issue, also under the sanitizers: a smaller problem leaves the scale too weakly
// observed for the stated bounds.
constexpr int kKeyframes = 50, kPoints = 2000;

TEST(SyntheticBundleAdjustment, ConvergesToGroundTruthFromANoisyStart) {
  test::SyntheticBundleAdjustment ba = test::makeSyntheticBundleAdjustment(kKeyframes, kPoints);
  ASSERT_GT(ba.observations, static_cast<std::size_t>(kPoints) * 4);
  OptimizerOptions options;
  options.linear_solver = ceres::SPARSE_SCHUR;
  options.max_iterations = 100;
  options.function_tolerance = 1e-12;
  options.verbose = std::getenv("MVP_VERBOSE") != nullptr;
  options.threads = 2;
  Values values = ba.start;
  double start_position = 0;
  for (int k = 0; k < kKeyframes; ++k) {
    start_position = std::max(start_position, (values.pose(X(k)).translation() - ba.truth.pose(X(k)).translation()).norm());
  }
  ASSERT_GT(start_position, 0.05);  // the start is really noisy
  Optimizer optimizer(options);
  const OptimizationSummary summary = optimizer.optimize(ba.graph, values);
  ASSERT_TRUE(summary.usable) << summary.report;
  EXPECT_TRUE(summary.converged) << summary.report;
  // At the optimum the cost (half the squared whitened residuals) is about half the residual count.
  const double residuals = 2.0 * static_cast<double>(ba.observations) + 15.0 * (kKeyframes - 1);
  EXPECT_LT(summary.final_cost, 1e-2 * summary.initial_cost);
  EXPECT_LT(summary.final_cost, 0.6 * residuals);

  double worst_position = 0, worst_rotation = 0, worst_velocity = 0, worst_gyro = 0, worst_accel = 0;
  for (int k = 0; k < kKeyframes; ++k) {
    const SE3 estimate = values.pose(X(k)), truth = ba.truth.pose(X(k));
    worst_position = std::max(worst_position, (estimate.translation() - truth.translation()).norm());
    worst_rotation = std::max(worst_rotation, so3::log(Eigen::Matrix3d(truth.rotation().transpose() * estimate.rotation())).norm());
    worst_velocity = std::max(worst_velocity, (values.velocity(V(k)) - ba.truth.velocity(V(k))).norm());
    worst_gyro = std::max(worst_gyro, (values.bias(B(k)).gyro - ba.truth.bias(B(k)).gyro).norm());
    worst_accel = std::max(worst_accel, (values.bias(B(k)).accel - ba.truth.bias(B(k)).accel).norm());
  }
  std::vector<double> point_errors;
  for (const Key& key : values.keys()) {
    if (key.symbol() == 'L') point_errors.push_back((values.point(key) - ba.truth.point(key)).norm());
  }
  std::nth_element(point_errors.begin(), point_errors.begin() + point_errors.size() / 2, point_errors.end());
  const double median_point = point_errors[point_errors.size() / 2];

  // Start: 5 cm / 0.6 deg per pose (sigma per axis), 10 cm per point, 5 cm/s per velocity, zero bias.
  // The bounds leave room for the scale, which the IMU observes to a few tenths of a percent over 5 s.
  EXPECT_LT(worst_position, 0.03);
  EXPECT_LT(worst_rotation, 2e-3);
  EXPECT_LT(worst_velocity, 0.02);
  EXPECT_LT(median_point, 0.03);
  EXPECT_LT(worst_gyro, 1e-3);
  EXPECT_LT(worst_accel, 0.05);
  std::printf("BA %d keyframes, %zu points, %zu observations: %d iterations, %.3f s, %s\n", kKeyframes,
              point_errors.size(), ba.observations, summary.iterations, summary.solve_time_s, summary.report.c_str());
  std::printf("  worst position %.4f m, rotation %.5f rad, velocity %.4f m/s, median point %.4f m\n", worst_position,
              worst_rotation, worst_velocity, median_point);
}

// Ceres orders an elimination group by address; the solution must not follow the heap. The same start is
// laid out twice, the second time with its variables allocated in reverse and spaced apart.
TEST(SyntheticBundleAdjustment, TheSolutionDoesNotDependOnWhereTheHeapPutTheVariables) {
  test::SyntheticBundleAdjustment ba = test::makeSyntheticBundleAdjustment(12, 300);
  Values forward = ba.start, reversed;
  std::vector<Key> keys = ba.start.keys();
  std::reverse(keys.begin(), keys.end());
  std::vector<std::unique_ptr<double[]>> spacers;
  for (const Key& key : keys) {
    spacers.push_back(std::make_unique<double[]>(16 + spacers.size() % 7));
    reversed.insert(key, ba.start.type(key), ba.start.data(key));
  }
  OptimizerOptions options;
  options.linear_solver = ceres::SPARSE_SCHUR;
  options.max_iterations = 20;
  options.threads = 1;
  ASSERT_TRUE(Optimizer(options).optimize(ba.graph, forward).usable);
  ASSERT_TRUE(Optimizer(options).optimize(ba.graph, reversed).usable);
  for (const Key& key : ba.start.keys()) {
    const int size = ba.start.type(key).ambient_size;
    for (int i = 0; i < size; ++i) {
      ASSERT_EQ(forward.data(key)[i], reversed.data(key)[i]) << key.str() << "[" << i << "]";
    }
  }
}

}  // namespace
}  // namespace mvp
