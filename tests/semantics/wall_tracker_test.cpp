#include "semantics/wall_tracker.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace mvp {
namespace {

FittedWall fit(double azimuth, double distance, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, int inliers) {
  FittedWall w;
  w.plane = VerticalPlane{azimuth, distance};
  w.p0 = p0;
  w.p1 = p1;
  w.inliers.resize(static_cast<std::size_t>(inliers));
  return w;
}

SE3 poseAt(double x, double y, double yaw) {
  return SE3(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())), Eigen::Vector3d(x, y, 1.3));
}

TEST(WallTracker, ConfirmsAWallRefittedAtThreeKeyframes) {
  WallTracker tracker{WallTrackParams{}};
  // The wall y = 0 facing +y (azimuth pi/2, distance 0), seen growing as the camera walks along it.
  tracker.update(1, poseAt(1, 2, 0), {fit(M_PI / 2, 0.0, {0, 0}, {2, 0}, 30)});
  ASSERT_EQ(tracker.walls().size(), 1u);
  EXPECT_EQ(tracker.walls()[0].state, WallState::Tentative);
  tracker.update(2, poseAt(2, 2, 0.1), {fit(M_PI / 2 + 0.01, 0.03, {1, 0}, {3.5, 0}, 40)});
  EXPECT_TRUE(tracker.confirmed().empty());
  tracker.update(3, poseAt(3, 2, 0.2), {fit(M_PI / 2 - 0.01, -0.02, {3, 0}, {5, 0}, 35)});
  ASSERT_EQ(tracker.confirmed().size(), 1u);
  const TrackedWall& wall = *tracker.confirmed()[0];
  EXPECT_EQ(wall.measurements.size(), 3u);
  EXPECT_NEAR(wall.plane.azimuth, M_PI / 2 + 0.01, 1e-12);  // the best-supported fit (40 inliers)
  EXPECT_NEAR(std::min(wall.p0.x(), wall.p1.x()), 0.0, 0.05);
  EXPECT_NEAR(std::max(wall.p0.x(), wall.p1.x()), 5.0, 0.05);
}

TEST(WallTracker, ARejectedWallAbsorbsItsRefitsAndReturnsWhenTheEvidenceTurns) {
  WallTracker tracker{WallTrackParams{}};
  bool open_space = true;
  const auto judge = [&](TrackedWall&) { return open_space; };
  for (std::uint64_t kf = 1; kf <= 4; ++kf) {
    tracker.update(kf, poseAt(1, 2, 0), {fit(M_PI / 2, 0.0, {0, 0}, {3, 0}, 30)});
    EXPECT_EQ(tracker.judge(judge), 1u);
  }
  ASSERT_EQ(tracker.walls().size(), 1u);  // one wall, not a new one per re-fit
  EXPECT_EQ(tracker.walls()[0].state, WallState::Rejected);
  EXPECT_EQ(tracker.walls()[0].measurements.size(), 4u);
  EXPECT_TRUE(tracker.confirmed().empty());
  EXPECT_STREQ(toString(WallState::Rejected), "rejected");
  open_space = false;
  EXPECT_EQ(tracker.judge(judge), 0u);
  EXPECT_EQ(tracker.confirmed().size(), 1u);  // re-fitted four times: confirmed again
}

TEST(WallTracker, KeepsEachKeyframesMeasurementInItsOwnFrame) {
  WallTracker tracker{WallTrackParams{}};
  const SE3 pose = poseAt(2, 3, 0.7);
  tracker.update(7, pose, {fit(M_PI / 2, 0.0, {0, 0}, {4, 0}, 30)});
  const WallMeasurement& m = tracker.walls()[0].measurements[0];
  EXPECT_EQ(m.keyframe, 7u);
  // Carried back to the world with the keyframe pose it is the fitted wall: n_w = R n_b, d_w = d_b + n_w . t.
  const Eigen::Vector3d n_w = pose.rotation() * m.normal_body;
  EXPECT_NEAR(n_w.x(), 0.0, 1e-12);
  EXPECT_NEAR(n_w.y(), 1.0, 1e-12);
  EXPECT_NEAR(m.distance_body + n_w.dot(pose.translation()), 0.0, 1e-12);
  EXPECT_NEAR(m.distance_body, -3.0, 1e-12);  // the keyframe is 3 m in front of the wall
}

TEST(WallTracker, DropsTentativeWallsNoLongerRefittedAndKeepsFacingsApart) {
  WallTrackParams params;
  params.drop_after_keyframes = 2;
  WallTracker tracker(params);
  // Two faces of one 0.2 m thick wall: opposite normals, never the same wall.
  tracker.update(1, poseAt(0, 0, 0), {fit(M_PI / 2, 0.0, {0, 0}, {3, 0}, 30), fit(-M_PI / 2, 0.2, {0, -0.2}, {3, -0.2}, 30)});
  EXPECT_EQ(tracker.walls().size(), 2u);
  tracker.update(2, poseAt(0, 0, 0), {fit(M_PI / 2, 0.0, {0, 0}, {3, 0}, 30)});
  tracker.update(3, poseAt(0, 0, 0), {});
  ASSERT_EQ(tracker.walls().size(), 1u);  // the back face was fitted once, two keyframes ago
  EXPECT_NEAR(tracker.walls()[0].plane.azimuth, M_PI / 2, 1e-12);
}

TEST(WallTracker, MergesWallsThatGrowIntoEachOther) {
  WallTracker tracker{WallTrackParams{}};
  tracker.update(1, poseAt(0, 0, 0), {fit(0.0, 2.0, {2, 0}, {2, 1}, 30), fit(0.0, 2.0, {2, 3.5}, {2, 4.5}, 30)});
  ASSERT_EQ(tracker.walls().size(), 2u);  // 2.5 m apart along the wall
  tracker.update(2, poseAt(0, 0, 0), {fit(0.0, 2.01, {2, 0.5}, {2, 4}, 50)});
  ASSERT_EQ(tracker.walls().size(), 1u);
  const TrackedWall& wall = tracker.walls()[0];
  EXPECT_NEAR(std::min(wall.p0.y(), wall.p1.y()), 0.0, 1e-9);
  EXPECT_NEAR(std::max(wall.p0.y(), wall.p1.y()), 4.5, 1e-9);
  EXPECT_EQ(wall.measurements.size(), 2u);  // keyframes 1 and 2, each once
}

TEST(WallTracker, KeepsThePiecesOfAWallEitherSideOfADoorApart) {
  // The fitter splits a wall at gaps over 0.6 m; fits whose ends reach 0.9 m apart across a 1 m door (a
  // point on each jamb) are two walls, not one bridging the door, however often they are re-fitted.
  WallTracker tracker{WallTrackParams{}};
  for (std::uint64_t kf = 1; kf <= 3; ++kf) {
    tracker.update(kf, poseAt(0, 0, 0), {fit(0.0, 2.0, {2, 0}, {2, 1.05}, 30), fit(0.0, 2.0, {2, 1.95}, {2, 3}, 30)});
  }
  EXPECT_EQ(tracker.confirmed().size(), 2u);
  // Pieces that leave less than the fitter's gap are one wall.
  WallTracker close{WallTrackParams{}};
  close.update(1, poseAt(0, 0, 0), {fit(0.0, 2.0, {2, 0}, {2, 1.05}, 30), fit(0.0, 2.0, {2, 1.55}, {2, 3}, 30)});
  EXPECT_EQ(close.walls().size(), 1u);
}

TEST(WallTracker, SplitsAWallAtADoorwayAndTheRefitsOfOnePieceStayWithIt) {
  // The wall x = 2 from y = 0 to 4, fitted across a door at y 1.25-2.25 (a gap the fitter bridged).
  WallTracker tracker{WallTrackParams{}};
  for (std::uint64_t kf = 1; kf <= 3; ++kf) tracker.update(kf, poseAt(0, 0, 0), {fit(0.0, 2.0, {2, 0}, {2, 4}, 40)});
  ASSERT_EQ(tracker.confirmed().size(), 1u);
  const int id = tracker.walls()[0].id;
  tracker.judge([](TrackedWall& wall) {  // the sight lines as the occlusion check would have tallied them
    for (double y : {0.5, 0.7}) wall.sight_lines.ending.push_back({2, y});
    for (double y : {2.5, 3.0, 3.5}) wall.sight_lines.ending.push_back({2, y});
    wall.sight_lines.through.push_back({2, 1.7});
    wall.stretches = "sssss" "oooo" "sssssss" ".";
    return false;
  });
  EXPECT_EQ(tracker.splitAtDoorways([](const TrackedWall& w) -> std::optional<Doorway> {
    if (w.stretches.size() < 16) return std::nullopt;
    return Doorway{1.25, 2.25, 5, 9};
  }), 1u);
  ASSERT_EQ(tracker.confirmed().size(), 2u);
  const TrackedWall& kept = tracker.walls()[0];   // more lines ended on the far piece: it keeps the id
  const TrackedWall& piece = tracker.walls()[1];
  EXPECT_EQ(kept.id, id);
  EXPECT_NE(piece.id, id);
  EXPECT_NEAR(kept.p0.y(), 2.25, 1e-12);
  EXPECT_NEAR(kept.p1.y(), 4.0, 1e-12);
  EXPECT_NEAR(piece.p0.y(), 0.0, 1e-12);
  EXPECT_NEAR(piece.p1.y(), 1.25, 1e-12);
  EXPECT_EQ(kept.stretches, "sssssss.");
  EXPECT_EQ(piece.stretches, "sssss");
  EXPECT_EQ(kept.sight_lines.ending.size(), 3u);
  EXPECT_EQ(piece.sight_lines.ending.size(), 2u);
  EXPECT_TRUE(kept.sight_lines.through.empty() && piece.sight_lines.through.empty());  // the door's lines go with neither
  EXPECT_EQ(kept.measurements.size(), 3u);
  EXPECT_EQ(piece.measurements.size(), 3u);
  // A re-fit of one piece alone stays with it: the door keeps them further apart than the tracker joins.
  tracker.update(4, poseAt(0, 0, 0), {fit(0.0, 2.0, {2, 0.1}, {2, 1.2}, 30)});
  ASSERT_EQ(tracker.walls().size(), 2u);
  EXPECT_EQ(tracker.walls()[1].measurements.size(), 4u);
}

TEST(WallTracker, TrimsAWallAtItsOpenEndsAndKeepsItsSightLines) {
  // The wall x = 2 from y = 0 to 4, its last metre past the corner it ended at.
  WallTracker tracker{WallTrackParams{}};
  for (std::uint64_t kf = 1; kf <= 3; ++kf) tracker.update(kf, poseAt(0, 0, 0), {fit(0.0, 2.0, {2, 0}, {2, 4}, 40)});
  tracker.judge([](TrackedWall& wall) {
    wall.sight_lines.ending = {{2, 1.0}, {2, 2.0}};
    wall.sight_lines.through = {{2, 3.5}, {2, 3.6}};
    return false;
  });
  const auto trimmed = tracker.trimEnds([](const TrackedWall&) { return std::make_pair(0.25, 1.0); },
                                        [](const TrackedWall& w) { return std::to_string((w.p1 - w.p0).norm()); });
  EXPECT_EQ(trimmed, 1u);
  const TrackedWall& wall = tracker.walls()[0];
  EXPECT_NEAR(wall.p0.y(), 0.25, 1e-12);
  EXPECT_NEAR(wall.p1.y(), 3.0, 1e-12);
  EXPECT_EQ(wall.stretches, std::to_string(2.75));  // given anew for the trimmed extent
  EXPECT_EQ(wall.sight_lines.through.size(), 2u);    // a re-fit that extends it again meets them
  EXPECT_EQ(tracker.trimEnds([](const TrackedWall&) { return std::make_pair(0.0, 0.0); },
                             [](const TrackedWall&) { return std::string(); }), 0u);
}

TEST(WallTracker, AWallMovesRigidlyAndStaysVertical) {
  TrackedWall wall;
  wall.plane = {M_PI / 2, 0.0};  // y = 0, facing +y
  wall.p0 = {0, 0};
  wall.p1 = {4, 0};
  wall.measurements = {{3, Eigen::Vector3d::UnitY(), 0.0, 10}, {5, Eigen::Vector3d::UnitY(), 0.0, 40}};
  // A quarter turn about z, a shift, and a small tilt the result must not inherit.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const TrackedWall moved = movedBy(wall, SE3(R, Eigen::Vector3d(1, 0, 0.5)));
  EXPECT_NEAR(moved.plane.normal().x(), -1.0, 1e-4);
  EXPECT_NEAR(moved.plane.normal().z(), 0.0, 1e-12);
  EXPECT_NEAR(moved.plane.signedDistance({1, 0, 0}), 0.0, 1e-9);
  EXPECT_NEAR((moved.p0 - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-3);
  EXPECT_NEAR((moved.p1 - Eigen::Vector2d(1, 4)).norm(), 0.0, 1e-3);
  EXPECT_NEAR(moved.plane.signedDistance({moved.p1.x(), moved.p1.y(), 0}), 0.0, 1e-9);
  EXPECT_EQ(moved.measurements.size(), 2u);  // measurements are in their keyframes' frames: unchanged
  EXPECT_EQ(bestMeasurement(moved).keyframe, 5u);
}

TEST(WallTracker, ARescaledMapScalesTheWallsAndTheirMeasuredDistances) {
  WallTracker tracker{WallTrackParams{}};
  // The wall y = 1 from x = 0 to 4, fitted 2 m off at keyframe 7 and 1 m off at keyframe 8.
  tracker.update(7, poseAt(2, 3, 0.0), {fit(M_PI / 2, 1.0, {0, 1}, {4, 1}, 40)});
  tracker.update(8, poseAt(3, 2, 0.0), {fit(M_PI / 2, 1.0, {0, 1}, {4, 1}, 30)});
  ASSERT_EQ(tracker.walls().size(), 1u);
  // Every length of the map grows by 10 % about the world origin, as the keyframes and points do.
  tracker.rescale(1.1);
  const TrackedWall& wall = tracker.walls()[0];
  EXPECT_NEAR(wall.plane.signedDistance({0, 1.1, 0}), 0.0, 1e-9);
  EXPECT_NEAR(wall.plane.normal().y(), 1.0, 1e-12);
  EXPECT_NEAR(std::min(wall.p0.x(), wall.p1.x()), 0.0, 1e-9);
  EXPECT_NEAR(std::max(wall.p0.x(), wall.p1.x()), 4.4, 1e-9);
  ASSERT_EQ(wall.measurements.size(), 2u);
  // Seen from the rescaled keyframes (at 1.1 x their positions) the wall is where it was measured.
  EXPECT_NEAR(wall.measurements[0].distance_body, 1.1 * (1.0 - 3.0), 1e-9);
  EXPECT_NEAR(wall.measurements[1].distance_body, 1.1 * (1.0 - 2.0), 1e-9);
}

}  // namespace
}  // namespace mvp
