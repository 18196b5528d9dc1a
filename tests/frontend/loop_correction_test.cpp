#include "frontend/loop/loop_correction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "factors/relative_4dof_factor.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

// A 40-keyframe walk round a 6 m circle, estimated with a yaw drift of 0.2 deg per keyframe (8 deg at the
// end, up to 0.8 m off), and the loop from the last keyframe back to the third one measured exactly.
struct DriftedCircle {
  static constexpr int kCount = 40;
  Rig rig = test::syntheticRig();
  Map map;
  std::vector<KeyFrameId> ids;
  std::vector<SE3> truth;
  MapPointId last_point = 0;

  static SE3 onCircle(double angle) {
    return SE3(rotationFromYaw(angle + std::numbers::pi / 2), Eigen::Vector3d(6 * std::cos(angle), 6 * std::sin(angle), 1.5));
  }

  DriftedCircle() {
    SE3 estimate = onCircle(0);
    for (int k = 0; k < kCount; ++k) {
      truth.push_back(onCircle(2 * std::numbers::pi * k / kCount));
      if (k > 0) {
        const SE3 step = truth[k - 1].inverse() * truth[k];
        estimate = estimate * SE3(rotationFromYaw(0.2 * std::numbers::pi / 180), Eigen::Vector3d::Zero()) * step;
      }
      KeyFrame kf;
      kf.T_world_imu = estimate;
      kf.velocity = estimate.rotation() * Eigen::Vector3d(1, 0, 0);
      if (!ids.empty()) kf.previous = ids.back();
      CameraFeatures features;
      features.descriptors = cv::Mat::zeros(1, 32, CV_8UC1);
      features.keypoints.emplace_back(cv::Point2f(320, 240), 31.f);
      features.bearings.push_back(Eigen::Vector3d::UnitZ());
      kf.cameras = {features};
      ids.push_back(map.addKeyFrame(kf));
    }
    // A point mapped by the last keyframe, 3 m in front of its camera.
    const KeyFrame& last = map.keyFrame(ids.back());
    last_point = map.addMapPoint(last.T_world_cam(rig.cameras[0].T_imu_cam) * Eigen::Vector3d(0, 0, 3),
                                 {ids.back(), 0, 0}, rig);
  }

  LoopEdge exactLoop() const {
    return {ids[2], ids.back(), Relative4DofFactor::relativeOf(truth[2], truth.back())};
  }
  double worstError() const {
    double worst = 0;
    for (int k = 0; k < kCount; ++k) {
      worst = std::max(worst, (map.keyFrame(ids[k]).T_world_imu.translation() - truth[k].translation()).norm());
    }
    return worst;
  }
};

TEST(LoopCorrection, AnExactLoopEdgeTakesMostOfTheDriftOut) {
  DriftedCircle circle;
  const double before = circle.worstError();
  ASSERT_GT(before, 0.5);
  const SE3 first = circle.map.keyFrame(circle.ids[0]).T_world_imu;
  const Eigen::Vector3d point_in_last =
      circle.map.keyFrame(circle.ids.back()).T_world_imu.inverse() * circle.map.mapPoint(circle.last_point).position;

  const LoopSolution solution = solveLoopCorrection(circle.map, {circle.exactLoop()}, LoopCorrectionParams{});
  EXPECT_LT(solution.final_cost, 0.01 * solution.initial_cost);
  const LoopWriteBack written = applyLoopSolution(circle.map, solution);

  EXPECT_EQ(written.keyframes_moved, static_cast<std::size_t>(DriftedCircle::kCount));
  EXPECT_LT(circle.worstError(), 0.25 * before);
  // The first keyframe holds the map's frame; the last one is where the loop says.
  EXPECT_LT((circle.map.keyFrame(circle.ids[0]).T_world_imu.translation() - first.translation()).norm(), 1e-6);
  EXPECT_LT((circle.map.keyFrame(circle.ids.back()).T_world_imu.translation() - circle.truth.back().translation()).norm(), 0.1);
  // The point moved with its keyframe, the velocity turned with it.
  const KeyFrame& last = circle.map.keyFrame(circle.ids.back());
  EXPECT_LT((last.T_world_imu.inverse() * circle.map.mapPoint(circle.last_point).position - point_in_last).norm(), 1e-9);
  EXPECT_LT((last.velocity - last.T_world_imu.rotation() * Eigen::Vector3d(1, 0, 0)).norm(), 1e-9);
}

TEST(LoopCorrection, KeepsRollAndPitchAndThePlanTargets) {
  DriftedCircle circle;
  KeyFrame& middle = circle.map.keyFrame(circle.ids[20]);
  middle.T_world_imu = SE3(middle.T_world_imu.rotation() * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                           middle.T_world_imu.translation());
  const Eigen::Matrix3d tilt_before = splitYawTilt(middle.T_world_imu.rotation()).tilt;
  const SE3 target = circle.truth[20];
  middle.plan_prior = KeyFrame::PlanPrior{target, {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}, true};

  applyLoopSolution(circle.map, solveLoopCorrection(circle.map, {circle.exactLoop()}, LoopCorrectionParams{}));
  const KeyFrame& moved = circle.map.keyFrame(circle.ids[20]);
  EXPECT_LT((splitYawTilt(moved.T_world_imu.rotation()).tilt - tilt_before).norm(), 1e-9);
  // The target is where the plan puts the keyframe: it pulls it there and does not move itself.
  EXPECT_LT((moved.plan_prior->target.translation() - target.translation()).norm(), 1e-12);
  EXPECT_LT((moved.T_world_imu.translation() - target.translation()).norm(), 0.1);
}

// The paper's Step 3: a prior from an interior wall stays out of the essential graph unless asked for.
TEST(LoopCorrection, TakesOnlyExteriorWallPriorsUnlessToldOtherwise) {
  DriftedCircle circle;
  const SE3 solved_without = solveLoopCorrection(circle.map, {circle.exactLoop()}, LoopCorrectionParams{}).after.at(circle.ids[20]);
  KeyFrame& middle = circle.map.keyFrame(circle.ids[20]);
  const SE3 target(circle.truth[20].rotation(), circle.truth[20].translation() + Eigen::Vector3d(0.5, 0.5, 0.0));
  middle.plan_prior = KeyFrame::PlanPrior{target, {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}, false};
  const SE3 interior_left_out = solveLoopCorrection(circle.map, {circle.exactLoop()}, LoopCorrectionParams{}).after.at(circle.ids[20]);
  EXPECT_LT((interior_left_out.translation() - solved_without.translation()).norm(), 1e-9);
  LoopCorrectionParams every_prior;
  every_prior.exterior_priors_only = false;
  const SE3 interior_in = solveLoopCorrection(circle.map, {circle.exactLoop()}, every_prior).after.at(circle.ids[20]);
  EXPECT_LT((interior_in.translation() - target.translation()).norm(),
            (solved_without.translation() - target.translation()).norm() - 0.1);
}

TEST(LoopCorrection, AKeyFrameMadeAfterTheSolveMovesWithTheNewestSolvedOne) {
  DriftedCircle circle;
  const LoopSolution solution = solveLoopCorrection(circle.map, {circle.exactLoop()}, LoopCorrectionParams{});
  KeyFrame later;
  later.T_world_imu = circle.map.keyFrame(circle.ids.back()).T_world_imu * SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.3, 0, 0));
  later.previous = circle.ids.back();
  const KeyFrameId id = circle.map.addKeyFrame(later);
  const SE3 relative = circle.map.keyFrame(circle.ids.back()).T_world_imu.inverse() * later.T_world_imu;

  applyLoopSolution(circle.map, solution);
  const SE3 after = circle.map.keyFrame(circle.ids.back()).T_world_imu.inverse() * circle.map.keyFrame(id).T_world_imu;
  EXPECT_LT((after.translation() - relative.translation()).norm(), 1e-9);
}

TEST(LoopCorrection, AnEmptyMapIsAnError) {
  EXPECT_THROW(solveLoopCorrection(Map(), {}, LoopCorrectionParams{}), Error);
}

}  // namespace
}  // namespace mvp
