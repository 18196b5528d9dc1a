#include "frontend/tracking/local_map_tracking.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <shared_mutex>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/frontend/one_keyframe_map.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using Scene = test::OneKeyFrameMap;

double rotationErrorDeg(const SE3& a, const SE3& b) {
  return so3::log(Eigen::Matrix3d(a.rotation().transpose() * b.rotation())).norm() / kDeg;
}

TEST(LocalMapTracking, TracksPointsInTheirCreatingCameraAndRefinesThePose) {
  Scene s;
  const SE3 truth = s.T_world_kf * SE3(so3::exp(Eigen::Vector3d(0, 0, 5 * kDeg)), Eigen::Vector3d(0.1, 0.02, 0));
  const SE3 predicted = truth * SE3::exp((Vector6d() << 0.01, -0.01, 0.015, 0.03, 0.02, -0.02).finished());
  const std::vector<CameraFeatures> frame = s.frameAt(truth);
  const std::shared_lock lock(s.map.mutex());
  const LocalMapTrackingResult r = trackLocalMap(s.map, s.ids, frame, s.rig, predicted, {});
  ASSERT_TRUE(r.tracked);
  EXPECT_GT(r.inliers, s.ids.size() * 85 / 100);
  EXPECT_LT(r.searched_in_other_camera, s.ids.size() / 10);  // only points that left cam0's view
  EXPECT_LT(rotationErrorDeg(r.T_world_imu, truth), 0.05);
  EXPECT_LT((r.T_world_imu.translation() - truth.translation()).norm(), 0.01);
  std::size_t linked = 0;
  for (const auto& camera : r.points) {
    for (const auto& point : camera) linked += point.has_value();
  }
  EXPECT_EQ(linked, r.inliers);
}

TEST(LocalMapTracking, AfterAHalfTurnThePointsAreFoundInTheOppositeCamera) {
  Scene s;
  // Turning 180 degrees about the IMU z axis swaps the hemispheres of the two cameras (axes along -y, +y).
  const SE3 truth = s.T_world_kf * SE3(so3::exp(Eigen::Vector3d(0, 0, 180 * kDeg)), Eigen::Vector3d(0.02, 0.0, 0.0));
  const SE3 predicted = truth * SE3::exp((Vector6d() << 0.01, 0.01, -0.01, 0.02, -0.02, 0.01).finished());
  const std::vector<CameraFeatures> frame = s.frameAt(truth);
  const LocalMapTrackingResult r = trackLocalMap(s.map, s.ids, frame, s.rig, predicted, {});
  ASSERT_TRUE(r.tracked);
  // Points that left cam0's view and are in cam1's; those in the band both lenses see stay with cam0.
  const SE3 T_cam0_world = (truth * s.rig.camera(0).T_imu_cam).inverse();
  const SE3 T_cam1_world = (truth * s.rig.camera(1).T_imu_cam).inverse();
  std::size_t moved = 0;
  for (const MapPointId id : s.ids) {
    Eigen::Vector2d uv;
    const Eigen::Vector3d& p = s.map.mapPoint(id).position;
    moved += !projectIntoCamera(s.rig.camera(0), T_cam0_world, p, &uv) && projectIntoCamera(s.rig.camera(1), T_cam1_world, p, &uv);
  }
  ASSERT_GT(moved, s.ids.size() / 2);
  EXPECT_NEAR(static_cast<double>(r.searched_in_other_camera), static_cast<double>(moved), 0.05 * moved);
  std::size_t in_cam1 = 0;
  for (const auto& point : r.points[1]) in_cam1 += point.has_value();
  EXPECT_GT(in_cam1, moved * 85 / 100);
  EXPECT_LT(rotationErrorDeg(r.T_world_imu, truth), 0.05);
}

TEST(LocalMapTracking, ReportsLostWhenTooFewPointsMatchAndChecksTheCameraCount) {
  Scene s;
  const SE3 truth = s.T_world_kf;
  std::vector<CameraFeatures> frame = s.frameAt(truth);
  LocalMapTrackingParams strict;
  strict.min_inliers = 100000;
  EXPECT_FALSE(trackLocalMap(s.map, s.ids, frame, s.rig, truth, strict).tracked);
  frame.pop_back();
  EXPECT_THROW(trackLocalMap(s.map, s.ids, frame, s.rig, truth, {}), Error);
}

TEST(LocalMapTrackingParams, ReadsNestedBlocks) {
  const LocalMapTrackingParams p = LocalMapTrackingParams::fromConfig(
      Config::fromString("{min_inliers: 50, matcher: {radius_px: 6}, optimizer: {rounds: 2}}", "t").root());
  EXPECT_EQ(p.min_inliers, 50);
  EXPECT_DOUBLE_EQ(p.matcher.radius_px, 6.0);
  EXPECT_EQ(p.optimizer.rounds, 2);
}

}  // namespace
}  // namespace mvp
