#include "frontend/tracking/relocalization.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <shared_mutex>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/frontend/one_keyframe_map.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Relocalization, FindsThePoseWhereTrackingFromAStaleGuessFails) {
  test::OneKeyFrameMap s;
  // 0.6 m and 25 degrees from the keyframe, the only guess a lost tracker has.
  const SE3 truth = s.T_world_kf * SE3(so3::exp(Eigen::Vector3d(0.05, 0.0, 25 * kDeg)), Eigen::Vector3d(0.4, -0.4, 0.1));
  const std::vector<CameraFeatures> frame = s.frameAt(truth);
  const std::shared_lock lock(s.map.mutex());
  ASSERT_FALSE(trackLocalMap(s.map, s.ids, frame, s.rig, s.T_world_kf, {}).tracked);

  const RelocalizationResult r = relocalize(s.map, s.ids, frame, s.rig, {}, {});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_GT(r.ransac_inliers, 100u);
  EXPECT_GT(r.tracked.inliers, s.ids.size() * 3 / 4);
  EXPECT_LT(so3::log(Eigen::Matrix3d(r.tracked.T_world_imu.rotation().transpose() * truth.rotation())).norm() / kDeg, 0.05);
  EXPECT_LT((r.tracked.T_world_imu.translation() - truth.translation()).norm(), 0.01);
}

TEST(Relocalization, UsesBothCamerasAfterAHalfTurn) {
  test::OneKeyFrameMap s;
  // Turned around: the map (made by cam0) is now in cam1's view only.
  const SE3 truth = s.T_world_kf * SE3(so3::exp(Eigen::Vector3d(0, 0, 175 * kDeg)), Eigen::Vector3d(0.3, 0.2, 0.0));
  const std::vector<CameraFeatures> frame = s.frameAt(truth);
  const std::shared_lock lock(s.map.mutex());
  const RelocalizationResult r = relocalize(s.map, s.ids, frame, s.rig, {}, {});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_LT((r.tracked.T_world_imu.translation() - truth.translation()).norm(), 0.01);
}

TEST(Relocalization, FailsWithAReasonWhereTheMapIsNotSeen) {
  test::OneKeyFrameMap s;
  std::vector<CameraFeatures> frame = s.frameAt(s.T_world_kf);
  for (CameraFeatures& camera : frame) {  // the same keypoints with unrelated descriptors
    std::mt19937 rng(17);
    for (int k = 0; k < camera.descriptors.rows; ++k) test::randomDescriptor(rng, camera.descriptors.ptr<unsigned char>(k));
  }
  const std::shared_lock lock(s.map.mutex());
  const RelocalizationResult r = relocalize(s.map, s.ids, frame, s.rig, {}, {});
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.failure.empty());
  frame.pop_back();
  EXPECT_THROW(relocalize(s.map, s.ids, frame, s.rig, {}, {}), Error);
}

TEST(RelocalizationParams, ReadsAndChecksKeys) {
  const RelocalizationParams p =
      RelocalizationParams::fromConfig(Config::fromString("{ratio: 0.8, min_matches: 20}", "t").root());
  EXPECT_DOUBLE_EQ(p.ratio, 0.8);
  EXPECT_EQ(p.min_matches, 20);
  EXPECT_THROW(RelocalizationParams::fromConfig(Config::fromString("{ratio: 2}", "t").root()), Error);
}

}  // namespace
}  // namespace mvp
