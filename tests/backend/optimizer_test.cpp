#include "backend/optimizer.hpp"

#include <gtest/gtest.h>

#include "core/geometry/so3.hpp"
#include "factors/plane_alignment_factor.hpp"
#include "factors/pose_prior_factor.hpp"
#include "factors/relative_4dof_factor.hpp"

namespace mvp {
namespace {

std::string errorOf(const FactorGraph& graph, Values& values) {
  try {
    Optimizer().optimize(graph, values);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Optimizer, FactorOnUnknownKeyIsAClearError) {
  Values values;
  values.insertVerticalPlane(W(0), VerticalPlane{0.1, 1.0});
  FactorGraph graph;
  graph.emplace<PlaneAlignmentFactor>(W(0), F(7), 0.01, 0.01);
  const std::string error = errorOf(graph, values);
  EXPECT_NE(error.find("plane_alignment on W0,F7"), std::string::npos) << error;
  EXPECT_NE(error.find("key F7 is not in the values"), std::string::npos) << error;
}

TEST(Optimizer, VariableWithoutManifoldIsAClearError) {
  static const VariableType quaternion_without_manifold{"raw_quaternion", 4, 3, nullptr};
  Values values;
  values.insert(W(0), quaternion_without_manifold, Eigen::Vector4d(0, 0, 0, 1));
  values.insert(F(0), quaternion_without_manifold, Eigen::Vector4d(0, 0, 0, 1));
  FactorGraph graph;
  // Sizes do not match the plane factor either; the manifold check comes first for the first key.
  graph.emplace<Relative4DofFactor>(W(0), F(0), Pose4Dof{}, 0.1, 0.1);
  const std::string error = errorOf(graph, values);
  EXPECT_NE(error.find("W0"), std::string::npos) << error;
  EXPECT_TRUE(error.find("no manifold") != std::string::npos || error.find("expects 7") != std::string::npos) << error;

  static const VariableType seven_without_manifold{"raw_pose", 7, 6, nullptr};
  Values poses;
  poses.insert(X(0), seven_without_manifold, Eigen::VectorXd::Unit(7, 3));
  FactorGraph prior;
  prior.emplace<PosePriorFactor>(X(0), SE3(), 0.1, 0.1);
  const std::string no_manifold = errorOf(prior, poses);
  EXPECT_NE(no_manifold.find("variable X0 of type 'raw_pose'"), std::string::npos) << no_manifold;
  EXPECT_NE(no_manifold.find("has no manifold"), std::string::npos) << no_manifold;
}

TEST(Optimizer, WrongVariableTypeAndNonFiniteValuesAreClearErrors) {
  Values values;
  values.insertPoint(X(0), Eigen::Vector3d::Zero());
  FactorGraph graph;
  graph.emplace<PosePriorFactor>(X(0), SE3(), 0.1, 0.1);
  EXPECT_NE(errorOf(graph, values).find("is a 'point' of 3 numbers, the factor expects 7"), std::string::npos);

  Values nan_values;
  nan_values.insertPose(X(0), SE3(Eigen::Quaterniond::Identity(), Eigen::Vector3d(NAN, 0, 0)));
  EXPECT_NE(errorOf(graph, nan_values).find("not finite"), std::string::npos) << errorOf(graph, nan_values);

  Values fine;
  fine.insertPose(X(0), SE3());
  graph.fix(X(9));
  EXPECT_NE(errorOf(graph, fine).find("fixed variable X9 is not in the values"), std::string::npos);
}

TEST(Optimizer, NanMeasurementIsRejectedWhenTheFactorIsMade) {
  EXPECT_THROW(PosePriorFactor(X(0), SE3(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, NAN, 0)), 0.1, 0.1),
               Error);
}

TEST(Optimizer, SolvesAndGivesTheMarginalCovariance) {
  Values values;
  values.insertPose(X(0), SE3(so3::exp(Eigen::Vector3d(0.3, 0.2, -0.1)), Eigen::Vector3d(1, 1, 1)));
  values.insertPose(X(1), SE3());
  FactorGraph graph;
  const SE3 target(so3::exp(Eigen::Vector3d(0.1, 0, 0)), Eigen::Vector3d(2, 0, 0));
  graph.emplace<PosePriorFactor>(X(0), target, 0.01, 0.02);
  graph.emplace<PosePriorFactor>(X(1), SE3(), 0.1, 0.1);
  graph.fix(X(1));
  OptimizerOptions options;
  options.linear_solver = ceres::DENSE_QR;
  Optimizer optimizer(options);
  const OptimizationSummary summary = optimizer.optimize(graph, values);
  EXPECT_TRUE(summary.converged) << summary.report;
  EXPECT_LT(summary.final_cost, 1e-12);
  EXPECT_LT((values.pose(X(0)).matrix() - target.matrix()).norm(), 1e-6);
  EXPECT_EQ(values.pose(X(1)).matrix(), SE3().matrix());  // fixed
  const Eigen::MatrixXd covariance = optimizer.marginalCovariance(X(0));
  ASSERT_EQ(covariance.rows(), 6);
  EXPECT_NEAR(covariance(0, 0), 1e-4, 1e-8);
  EXPECT_NEAR(covariance(5, 5), 4e-4, 1e-8);
  EXPECT_THROW(optimizer.marginalCovariance(X(1)), Error);
  EXPECT_THROW(optimizer.marginalCovariance(X(5)), Error);
}

TEST(Optimizer, RobustLossDownweightsAnOutlier) {
  Values values;
  values.insertPose(X(0), SE3());
  FactorGraph graph;
  for (int i = 0; i < 5; ++i) {
    auto prior = std::make_unique<PosePriorFactor>(X(0), SE3(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1, 0, 0)),
                                                   0.1, 0.1);
    prior->setLoss(RobustLoss::huber(1.0));
    graph.add(std::move(prior));
  }
  auto outlier = std::make_unique<PosePriorFactor>(X(0), SE3(Eigen::Quaterniond::Identity(), Eigen::Vector3d(50, 0, 0)),
                                                   0.1, 0.1);
  outlier->setLoss(RobustLoss::huber(1.0));
  graph.add(std::move(outlier));
  OptimizerOptions options;
  options.linear_solver = ceres::DENSE_QR;
  Optimizer(options).optimize(graph, values);
  EXPECT_LT(std::abs(values.pose(X(0)).translation().x() - 1.0), 0.1);
}

}  // namespace
}  // namespace mvp
