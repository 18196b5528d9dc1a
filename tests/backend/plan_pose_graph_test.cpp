// The 4-DoF pose graph of the plan integration (paper Sec. III-D, Step 2): relative 4-DoF edges from the
// drifted SLAM estimate plus anisotropic plan priors on the keyframes that observed a wall. The priors
// must fix yaw and the across-wall position and leave the along-wall direction to the odometry.
#include <gtest/gtest.h>

#include "backend/optimizer.hpp"
#include "core/geometry/pose4dof.hpp"
#include "factors/plan_prior_factor.hpp"
#include "factors/pose_prior_4dof_factor.hpp"
#include "factors/relative_4dof_factor.hpp"

namespace mvp {
namespace {

constexpr int kPoses = 20;
constexpr int kFirstCorrected = 10;
const Eigen::Vector3d kWallNormal = Eigen::Vector3d::UnitY();  // the wall runs along x

// Truth: walking along the wall on y = 0 with yaw 0. The estimate has the right shape but has drifted
// by a yaw error about the start, which swings it away from the wall (29 cm at the end).
constexpr double kYawDrift = 0.03;
SE3 truePose(int k) { return SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.5 * k, 0.0, 0.0)); }

std::vector<SE3> driftedPoses() {
  std::vector<SE3> poses;
  for (int k = 0; k < kPoses; ++k) poses.push_back(applyCorrection(Pose4Dof{kYawDrift, Eigen::Vector3d::Zero()}, truePose(k)));
  return poses;
}

struct PoseGraph {
  Values values;
  FactorGraph graph;
  std::vector<SE3> drifted = driftedPoses();
  double wrong_along_wall = 0.3;  // the targets' along-wall coordinate is off by this much

  explicit PoseGraph(bool with_plan_priors) {
    for (int k = 0; k < kPoses; ++k) values.insertPose(X(k), drifted[k], true);
    graph.emplace<PosePrior4DofFactor>(X(0), Pose4Dof::fromSE3(truePose(0)), 1e-4, 1e-4);
    for (int k = 0; k + 1 < kPoses; ++k) {
      graph.emplace<Relative4DofFactor>(X(k), X(k + 1), Relative4DofFactor::relativeOf(drifted[k], drifted[k + 1]),
                                        0.01, 0.05);
    }
    if (!with_plan_priors) return;
    for (int k = kFirstCorrected; k < kPoses; ++k) {
      const SE3 target(Eigen::Matrix3d::Identity(), truePose(k).translation() + Eigen::Vector3d(wrong_along_wall, 0, 0));
      graph.emplace<PlanPriorFactor>(X(k), target, std::vector<Eigen::Vector3d>{kWallNormal},
                                     PlanPriorWeights::propagation());
    }
  }
};

OptimizerOptions poseGraphOptions() {
  OptimizerOptions options;
  options.linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_iterations = 50;
  options.covariance = ceres::DENSE_SVD;
  return options;
}

TEST(PlanPoseGraph, PriorsFixYawAndAcrossWallAndLeaveAlongWallToTheOdometry) {
  PoseGraph problem(true);
  Optimizer optimizer(poseGraphOptions());
  const OptimizationSummary summary = optimizer.optimize(problem.graph, problem.values);
  ASSERT_TRUE(summary.usable) << summary.report;
  for (int k = kFirstCorrected; k < kPoses; ++k) {
    const SE3 pose = problem.values.pose(X(k));
    const double true_x = truePose(k).translation().x();
    // Across the wall and in yaw: onto the plan.
    EXPECT_GT(std::abs(problem.drifted[k].translation().y()), 0.1) << k;
    EXPECT_LT(std::abs(pose.translation().y()), 5e-3) << k;
    EXPECT_LT(std::abs(yawOf(pose.quaternion())), 1e-3) << k;
    // Along the wall the targets (off by 30 cm) only pull against the tangent floor tau: the odometry's
    // shape (the true x) keeps most of it, where across the wall over 98% of the error was removed.
    EXPECT_LT(std::abs(pose.translation().x() - true_x), problem.wrong_along_wall / 3.0) << k;
  }
}

TEST(PlanPoseGraph, CovarianceShrinksAcrossTheWallAndInYawButNotAlongIt) {
  PoseGraph with(true), without(false);
  Optimizer a(poseGraphOptions()), b(poseGraphOptions());
  ASSERT_TRUE(a.optimize(with.graph, with.values).usable);
  ASSERT_TRUE(b.optimize(without.graph, without.values).usable);
  // Tangent of the 4-DoF manifold: [yaw, x, y, z].
  const Eigen::MatrixXd constrained = a.marginalCovariance(X(kPoses - 1));
  const Eigen::MatrixXd free = b.marginalCovariance(X(kPoses - 1));
  EXPECT_GT(free(2, 2) / constrained(2, 2), 100.0);  // across the wall
  EXPECT_GT(free(0, 0) / constrained(0, 0), 5.0);    // yaw
  EXPECT_LT(free(1, 1) / constrained(1, 1), 2.0);    // along the wall: nearly as free as before
  EXPECT_GT(constrained(1, 1), 50.0 * constrained(2, 2));
}

}  // namespace
}  // namespace mvp
