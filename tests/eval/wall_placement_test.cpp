#include "eval/wall_placement.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/pose4dof.hpp"
#include "eval/wall_evaluation.hpp"
#include "tests/eval/wall_test_support.hpp"

namespace mvp::eval {
namespace {

// A cam0 pose looking along +x (camera z forward, y down), at `position`, turned by `yaw` about world z.
SE3 cameraPose(const Eigen::Vector3d& position, double yaw) {
  Eigen::Matrix3d R_level;
  R_level << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return SE3(rotationFromYaw(yaw) * R_level, position);
}

// The estimate drifted by `drift` (world to world) from the truth at every pose.
struct Trajectories {
  std::vector<StampedPose> truth, estimate;
};
Trajectories drifted(const Pose4Dof& drift) {
  Trajectories out;
  for (int i = 0; i <= 100; ++i) {
    const double t = 100.0 + 0.1 * i;
    const SE3 truth = cameraPose({0.1 * i, 0.5 * std::sin(0.1 * i), 1.4}, 0.02 * i);
    out.truth.push_back({t, truth});
    out.estimate.push_back({t, drift.toSE3() * truth});
  }
  return out;
}

TEST(WallPlacement, UndoesTheDriftOfTheReferenceKeyframe) {
  // The wall y = 3 (x 2..6, facing -y), detected while the estimate was 0.4 m and 3 deg off: walls.json
  // has it where the drifted estimate put it.
  const Pose4Dof drift{3.0 * M_PI / 180.0, {0.3, -0.25, 0.0}};
  const Trajectories trajectories = drifted(drift);
  const WallFace truth = test::face({2, 3}, {6, 3}, {0, -1});
  const auto move = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d((drift.toSE3() * Eigen::Vector3d(p.x(), p.y(), 0.0)).head<2>());
  };
  Wall detected = test::detectedWall(test::face(move(truth.p0), move(truth.p1),
                                                rotationFromYaw(drift.yaw).topLeftCorner<2, 2>() * truth.normal),
                                     std::nullopt);
  detected.reference_stamp_s = 104.02;  // within the tolerance of the pose at 104.0
  Wall unstamped = detected;
  unstamped.reference_stamp_s.reset();
  Wall outside = detected;
  outside.reference_stamp_s = 200.0;  // after the trajectory

  const PlacedWalls placed =
      placeAtReferenceKeyframes({detected, unstamped, outside}, trajectories.truth, trajectories.estimate, 0.05);
  EXPECT_EQ(placed.placed, 1u);
  EXPECT_EQ(placed.not_placed, 2u);
  EXPECT_NEAR((placed.walls[0].face.p0 - truth.p0).norm(), 0.0, 1e-9);
  EXPECT_NEAR((placed.walls[0].face.p1 - truth.p1).norm(), 0.0, 1e-9);
  EXPECT_NEAR((placed.walls[0].face.normal - truth.normal).norm(), 0.0, 1e-9);
  // The walls that cannot be placed stay where the file has them.
  EXPECT_EQ(placed.walls[1].face.p0, detected.face.p0);
  EXPECT_EQ(placed.walls[2].face.p1, detected.face.p1);
}

TEST(WallPlacement, ADetectionDriftedOffItsWallScoresAtItsKeyframe) {
  const Pose4Dof drift{0.0, {0.0, 0.45, 0.0}};  // beyond the 0.3 m the scoring allows
  const Trajectories trajectories = drifted(drift);
  const WallFace face = test::face({2, 3}, {6, 3}, {0, -1});
  Wall detected = test::detectedWall(test::face({2, 3.45}, {6, 3.45}, {0, -1}), std::nullopt);
  detected.reference_stamp_s = 103.0;
  const std::vector<Wall> ground_truth{test::groundTruthWall(face)};
  const std::vector<Eigen::Vector3d> map = test::pointsOn(face, 40);

  EXPECT_EQ(evaluateWalls(ground_truth, {detected}, map, true).detection.fp, 1u);
  const PlacedWalls placed = placeAtReferenceKeyframes({detected}, trajectories.truth, trajectories.estimate, 0.05);
  const WallEvaluation at_keyframe = evaluateWalls(ground_truth, placed.walls, map, true);
  EXPECT_EQ(at_keyframe.detection.tp, 1u);
  EXPECT_EQ(at_keyframe.detection.fp, 0u);
}

}  // namespace
}  // namespace mvp::eval
