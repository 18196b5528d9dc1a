#include "backend/optimizer_options.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

TEST(OptimizerOptions, ReadsEverySetting) {
  const Config config = Config::fromString(
      "linear_solver: sparse_normal_cholesky\ntrust_region: dogleg\nmax_iterations: 7\nthreads: 2\n"
      "max_time_s: 0.5\nfunction_tolerance: 1e-9\ngradient_tolerance: 1e-12\nparameter_tolerance: 1e-10\n"
      "verbose: false\ncovariance: dense_svd\n",
      "solver.yaml");
  const OptimizerOptions o = OptimizerOptions::fromConfig(config.root());
  EXPECT_EQ(o.linear_solver, ceres::SPARSE_NORMAL_CHOLESKY);
  EXPECT_EQ(o.trust_region, ceres::DOGLEG);
  EXPECT_EQ(o.max_iterations, 7);
  EXPECT_EQ(o.covariance, ceres::DENSE_SVD);
  const ceres::Solver::Options s = o.solverOptions();
  EXPECT_EQ(s.num_threads, 2);
  EXPECT_EQ(s.sparse_linear_algebra_library_type, ceres::SUITE_SPARSE);
  EXPECT_DOUBLE_EQ(s.max_solver_time_in_seconds, 0.5);
  std::string why;
  EXPECT_TRUE(s.IsValid(&why)) << why;
}

TEST(OptimizerOptions, DefaultsAreSparseSchurWithSuiteSparse) {
  const OptimizerOptions o = OptimizerOptions::fromConfig(Config::fromString("{}", "solver.yaml").root());
  EXPECT_EQ(o.linear_solver, ceres::SPARSE_SCHUR);
  std::string why;
  EXPECT_TRUE(o.solverOptions().IsValid(&why)) << why;
}

TEST(OptimizerOptions, TyposAndBadValuesAreErrors) {
  EXPECT_THROW(OptimizerOptions::fromConfig(Config::fromString("max_iteration: 5\n", "s.yaml").root()), Error);
  EXPECT_THROW(OptimizerOptions::fromConfig(Config::fromString("linear_solver: cholmod\n", "s.yaml").root()), Error);
  EXPECT_THROW(OptimizerOptions::fromConfig(Config::fromString("threads: 0\n", "s.yaml").root()), Error);
}

}  // namespace
}  // namespace mvp
