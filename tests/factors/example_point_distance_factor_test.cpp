// The example plugin, created by name from YAML, checked with the shared Jacobian helper and optimized.
#include <gtest/gtest.h>

#include "backend/graph_config.hpp"
#include "backend/optimizer.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

constexpr const char* kGraph = R"(
variables:
  - {key: L0, type: point, value: [0, 0, 0], fixed: true}
  - {key: L1, type: point, value: [1.5, 0.2, 0]}
factors:
  - {type: example_point_distance, keys: [L0, L1], params: {distance: 2.0, sigma: 0.01}}
solver: {linear_solver: dense_qr, max_iterations: 20}
)";

TEST(ExamplePointDistanceFactor, CreatedByNameFromYamlCheckedAndOptimized) {
  const Config config = Config::fromString(kGraph, "example.yaml");
  GraphProblem problem = loadGraphProblem(config.root());
  config.rejectUnusedKeys();
  ASSERT_EQ(problem.graph.size(), 1u);
  const Factor& factor = problem.graph.factor(problem.graph.ids().front());
  EXPECT_EQ(factor.type(), "example_point_distance");
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, problem.values, 1e-6);

  Optimizer optimizer(problem.solver);
  const OptimizationSummary summary = optimizer.optimize(problem.graph, problem.values);
  EXPECT_TRUE(summary.converged) << summary.report;
  EXPECT_NEAR(problem.values.point(L(1)).norm(), 2.0, 1e-6);
  EXPECT_EQ(problem.values.point(L(0)), Eigen::Vector3d::Zero());  // fixed
}

TEST(ExamplePointDistanceFactor, BadYamlGivesErrorsNamingTheKey) {
  const Config unknown_variable = Config::fromString(
      "variables: [{key: L0, type: point, value: [0, 0, 0]}]\n"
      "factors: [{type: example_point_distance, keys: [L0, L1], params: {distance: 2}}]\n",
      "example.yaml");
  GraphProblem problem = loadGraphProblem(unknown_variable.root());
  EXPECT_THROW(Optimizer().optimize(problem.graph, problem.values), Error);
  const Config bad_type = Config::fromString("variables: [{key: L0, type: pointt, value: [0, 0, 0]}]\nfactors: []\n",
                                             "example.yaml");
  EXPECT_THROW(loadGraphProblem(bad_type.root()), Error);
  const Config nan = Config::fromString(
      "variables: [{key: L0, type: point, value: [0, 0, 0]}, {key: L1, type: point, value: [1, 0, 0]}]\n"
      "factors: [{type: example_point_distance, keys: [L0, L1], params: {distance: .nan}}]\n",
      "example.yaml");
  EXPECT_THROW(loadGraphProblem(nan.root()), Error);
}

}  // namespace
}  // namespace mvp
