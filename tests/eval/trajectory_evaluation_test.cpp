// The known answers of the Hilti rules on constructed trajectories (issue 5, "Must show").
#include "eval/trajectory_evaluation.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/eval/test_trajectories.hpp"

namespace mvp::eval {
namespace {

using test::loopTrajectory;
using test::transformed;

TrajectoryEvaluation evaluate(const std::vector<StampedPose>& reference, const std::vector<StampedPose>& estimate) {
  return evaluateTrajectory(reference, estimate, TrajectoryRules{}, "gt.tum", "est.tum");
}

TEST(TrajectoryEvaluation, IdenticalTrajectoriesScore100) {
  const auto gt = loopTrajectory();
  const TrajectoryEvaluation e = evaluate(gt, gt);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);
  EXPECT_NEAR(e.ape_2d.rmse, 0.0, 1e-12);
  EXPECT_NEAR(e.ape_3d.rmse, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(e.score_localization, 100.0);
  EXPECT_NEAR(e.score_slam, 100.0, 1e-6);
}

TEST(TrajectoryEvaluation, PureOffsetIsZeroForSlamAndTheOffsetForLocalization) {
  const auto gt = loopTrajectory();
  const auto est = transformed(gt, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(3.0, 4.0, 0.0)));
  const TrajectoryEvaluation e = evaluate(gt, est);
  EXPECT_NEAR(e.ape_3d.rmse, 0.0, 1e-9);
  EXPECT_NEAR(e.ape_2d.rmse, 5.0, 1e-9);
  EXPECT_NEAR(e.ape_2d.max, 5.0, 1e-9);
  EXPECT_NEAR(e.score_localization, 100.0 * std::exp(-0.46052 * 5.0), 1e-6);
  EXPECT_NEAR(e.T_reference_estimate.translation().x(), -3.0, 1e-9);
}

TEST(TrajectoryEvaluation, RigidMotionOfTheWholeTrajectoryIsInvisibleToSlam) {
  const auto gt = loopTrajectory();
  const SE3 T(so3::exp(Eigen::Vector3d(0.1, -0.05, 2.0)), Eigen::Vector3d(-30.0, 7.0, 1.0));
  const TrajectoryEvaluation e = evaluate(gt, transformed(gt, T));
  EXPECT_NEAR(e.ape_3d.rmse, 0.0, 1e-8);
  EXPECT_NEAR(e.score_slam, 100.0, 1e-5);
  EXPECT_GT(e.ape_2d.rmse, 10.0);
  EXPECT_TRUE(e.T_reference_estimate.matrix().isApprox(T.inverse().matrix(), 1e-8));
}

TEST(TrajectoryEvaluation, ZErrorsDoNotCountForLocalization) {
  const auto gt = loopTrajectory();
  const auto est = transformed(gt, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.0, 2.5)));
  const TrajectoryEvaluation e = evaluate(gt, est);
  EXPECT_NEAR(e.ape_2d.rmse, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.score_localization, 100.0);
}

TEST(TrajectoryEvaluation, MissingTwoPercentOfPosesScoresZero) {
  const auto gt = loopTrajectory();
  std::vector<StampedPose> est;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    if (i % 50 != 0) est.push_back(gt[i]);  // every 50th pose missing: 2 %
  }
  const TrajectoryEvaluation e = evaluate(gt, est);
  EXPECT_LT(e.coverage, 0.99);
  EXPECT_GT(e.coverage, 0.975);
  // The poses that are there are perfect (the first evaluated reference pose, whose estimate is missing,
  // takes the free estimate 33 ms before it: 2 cm off, no interpolation) ...
  EXPECT_LT(e.ape_3d.rmse, 0.001);
  EXPECT_EQ(e.score_localization, 0.0);  // ... and still the run scores nothing
  EXPECT_EQ(e.score_slam, 0.0);
}

TEST(TrajectoryEvaluation, TheFirstFiveSecondsAreSkipped) {
  const auto gt = loopTrajectory(1000.0, 60.0, 30.0);  // 1801 poses
  auto est = gt;
  for (StampedPose& pose : est) {
    if (pose.t < 1005.0) pose.pose.translation().x() += 100.0;  // wrong only where nobody looks
  }
  const TrajectoryEvaluation e = evaluate(gt, est);
  EXPECT_EQ(e.reference_poses, 1801u);
  EXPECT_EQ(e.evaluated_poses, 1801u - 150u);  // 150 poses before t0 + 5 s
  EXPECT_DOUBLE_EQ(e.t_first_evaluated, 1005.0);
  EXPECT_NEAR(e.ape_2d.max, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);
  // The estimate may start late, as long as it covers the evaluated part.
  const std::vector<StampedPose> late(est.begin() + 150, est.end());
  EXPECT_DOUBLE_EQ(evaluate(gt, late).coverage, 1.0);
}

TEST(TrajectoryEvaluation, TimeOffsetsUpToTheToleranceStillMatch) {
  const auto gt = loopTrajectory();
  auto est = gt;
  for (StampedPose& pose : est) pose.t += 0.012;
  EXPECT_DOUBLE_EQ(evaluate(gt, est).coverage, 1.0);
}

TEST(TrajectoryEvaluation, AnEstimateAtAThirdOfTheRateCoversAThird) {
  const auto gt = loopTrajectory();
  std::vector<StampedPose> est;
  for (std::size_t i = 0; i < gt.size(); i += 3) est.push_back(gt[i]);
  const TrajectoryEvaluation e = evaluate(gt, est);
  EXPECT_NEAR(e.coverage, 1.0 / 3.0, 0.01);  // each estimated pose serves one reference pose only
  EXPECT_EQ(e.score_slam, 0.0);
}

TEST(TrajectoryEvaluation, PerPoseErrorsFollowTheReferenceTimes) {
  const auto gt = loopTrajectory();
  const TrajectoryEvaluation e = evaluate(gt, gt);
  ASSERT_EQ(e.per_pose.size(), e.matched_poses);
  EXPECT_DOUBLE_EQ(e.per_pose.front().t, e.t_first_evaluated);
  EXPECT_DOUBLE_EQ(e.per_pose.back().t, gt.back().t);
}

TEST(TrajectoryEvaluation, BadInputsNameTheFile) {
  const auto gt = loopTrajectory();
  const auto expect_error = [](auto&& call, const std::string& file) {
    try {
      call();
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.source(), file) << e.what();
    }
  };
  expect_error([&] { evaluate(gt, {}); }, "est.tum");
  expect_error([&] { evaluate({}, gt); }, "gt.tum");
  expect_error([&] { evaluate({gt.begin(), gt.begin() + 30}, gt); }, "gt.tum");  // nothing after 5 s
  auto shifted = gt;
  for (StampedPose& pose : shifted) pose.t += 1000.0;
  expect_error([&] { evaluate(gt, shifted); }, "est.tum");  // no overlap in time
  std::vector<StampedPose> line;
  for (int i = 0; i < 300; ++i) line.push_back({1000.0 + i / 30.0, SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(i, 0, 0))});
  expect_error([&] { evaluate(line, line); }, "est.tum");  // collinear: no SLAM alignment
}

}  // namespace
}  // namespace mvp::eval
