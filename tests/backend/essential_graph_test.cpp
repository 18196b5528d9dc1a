#include "backend/essential_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "factors/relative_4dof_factor.hpp"

namespace mvp {
namespace {

// A 10 x 6 m rectangle walked once, a keyframe every 0.5 m, slightly tilted bodies (roll 0.05 rad).
std::vector<SE3> truth() {
  std::vector<SE3> poses;
  const Eigen::Vector2d corners[] = {{0, 0}, {10, 0}, {10, 6}, {0, 6}, {0, 0}};
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector2d a = corners[side], b = corners[side + 1];
    const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
    const int steps = static_cast<int>((b - a).norm() / 0.5);
    for (int s = 0; s < steps; ++s) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(s) / steps);
      poses.emplace_back(rotationFromYaw(yaw) * tilt, Eigen::Vector3d(p.x(), p.y(), 1.3));
    }
  }
  return poses;
}

// Odometry with a yaw drift of 0.004 rad per keyframe (0.25 rad over the loop) and 1 % scale-free
// translation error: the SLAM estimate before the loop is closed.
std::vector<SE3> drifted(const std::vector<SE3>& truth) {
  std::vector<SE3> out{truth.front()};
  for (std::size_t k = 1; k < truth.size(); ++k) {
    Pose4Dof step = Relative4DofFactor::relativeOf(truth[k - 1], truth[k]);
    step.yaw += 0.004;
    step.t *= 1.01;
    const Pose4Dof previous = Pose4Dof::fromSE3(out.back());
    const Pose4Dof next = previous.compose(step);
    const Eigen::Matrix3d tilt = splitYawTilt(truth[k].rotation()).tilt;
    out.emplace_back(rotationFromYaw(next.yaw) * tilt, next.t);
  }
  return out;
}

EssentialGraphProblem problemFor(const std::vector<SE3>& estimate, const std::vector<SE3>& truth, bool loop) {
  EssentialGraphProblem problem;
  problem.poses = estimate;
  problem.fixed = {0};
  for (std::size_t k = 1; k < estimate.size(); ++k) {
    problem.edges.push_back({k - 1, k, Relative4DofFactor::relativeOf(estimate[k - 1], estimate[k]), 0.01, 0.05});
  }
  if (loop) {
    // The loop closure measured the last keyframe against the first one exactly.
    const std::size_t last = estimate.size() - 1;
    problem.edges.push_back({last, 0, Relative4DofFactor::relativeOf(truth[last], truth[0]), 0.001, 0.01});
  }
  return problem;
}

double maxError(const std::vector<SE3>& a, const std::vector<SE3>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k].translation() - b[k].translation()).norm());
  return worst;
}

TEST(EssentialGraph, ALoopEdgeRemovesMostOfTheDriftAndKeepsRollAndPitch) {
  const std::vector<SE3> gt = truth();
  const std::vector<SE3> estimate = drifted(gt);
  const double before = maxError(estimate, gt);
  ASSERT_GT(before, 1.0);
  const EssentialGraphResult without = optimizeEssentialGraph(problemFor(estimate, gt, false), essentialGraphOptions());
  EXPECT_NEAR(maxError(without.poses, estimate), 0.0, 1e-6);  // nothing to correct without the loop
  const EssentialGraphResult closed = optimizeEssentialGraph(problemFor(estimate, gt, true), essentialGraphOptions());
  EXPECT_LT(maxError(closed.poses, gt), 0.25 * before);
  EXPECT_LT(closed.final_cost, closed.initial_cost);
  for (std::size_t k = 0; k < gt.size(); ++k) {
    const Eigen::Matrix3d tilt_before = splitYawTilt(estimate[k].rotation()).tilt;
    const Eigen::Matrix3d tilt_after = splitYawTilt(closed.poses[k].rotation()).tilt;
    EXPECT_LT((tilt_before - tilt_after).norm(), 1e-9) << "keyframe " << k;
  }
}

TEST(EssentialGraph, PlanTargetsAnchorTheGraphWithoutAFixedKeyframe) {
  const std::vector<SE3> gt = truth();
  EssentialGraphProblem problem = problemFor(drifted(gt), gt, false);
  problem.fixed.clear();
  // Keyframes on the first and third sides corrected against walls facing +-y and +-x.
  for (std::size_t k : {5u, 15u, 30u, 45u}) {
    problem.plan_targets.push_back({k, gt[k], {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()}});
  }
  const EssentialGraphResult result = optimizeEssentialGraph(problem, essentialGraphOptions());
  for (std::size_t k : {5u, 15u, 30u, 45u}) {
    EXPECT_LT((result.poses[k].translation() - gt[k].translation()).norm(), 0.05) << "keyframe " << k;
  }
}

TEST(EssentialGraph, BadProblemsAreErrors) {
  const std::vector<SE3> gt = truth();
  EssentialGraphProblem problem = problemFor(gt, gt, false);
  problem.edges.push_back({0, gt.size(), Pose4Dof{}, 0.01, 0.05});
  EXPECT_THROW(optimizeEssentialGraph(problem, essentialGraphOptions()), Error);
  EssentialGraphProblem no_gauge = problemFor(gt, gt, false);
  no_gauge.fixed.clear();
  EXPECT_THROW(optimizeEssentialGraph(no_gauge, essentialGraphOptions()), Error);
}

}  // namespace
}  // namespace mvp
