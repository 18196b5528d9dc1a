#include "frontend/mapping/solve_followers.hpp"

#include <gtest/gtest.h>

#include "core/camera/kannala_brandt.hpp"

namespace mvp {
namespace {

// Four keyframes 0..3 on a line (two solved, two added during the solve), one point each.
class SolveFollowers : public ::testing::Test {
 protected:
  void SetUp() override {
    RigCamera camera;
    camera.name = "cam0";
    camera.model = std::make_shared<KannalaBrandt>(640, 640, std::array<double, 4>{200, 200, 320, 320},
                                                   std::array<double, 4>{0, 0, 0, 0});
    rig.cameras.push_back(camera);
    std::optional<KeyFrameId> previous;
    for (int k = 0; k < 4; ++k) {
      KeyFrame kf;
      kf.T_world_imu = SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(k, 0, 0));
      kf.velocity = Eigen::Vector3d::UnitX();
      kf.previous = previous;
      CameraFeatures features;
      features.camera = 0;
      features.descriptors = cv::Mat(1, 32, CV_8UC1, cv::Scalar(0));
      features.keypoints.emplace_back(100.f, 100.f, 31.f);
      features.bearings.push_back(Eigen::Vector3d::UnitZ());
      kf.cameras.push_back(features);
      previous = map.addKeyFrame(std::move(kf));
      keyframes.push_back(*previous);
      points.push_back(map.addMapPoint(Eigen::Vector3d(k, 0, 4), {*previous, 0, 0}, rig));
    }
  }
  Rig rig;
  Map map{1};
  std::vector<KeyFrameId> keyframes;
  std::vector<MapPointId> points;
};

TEST_F(SolveFollowers, KeyframesAndPointsAddedDuringTheSolveMoveAsTheNewestSolvedKeyframe) {
  const SE3 motion(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d(0.1, -0.3, 0.05));
  const SE3 older_motion(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.5, 0.0));
  // The solve held keyframes 0 and 1 and their points, and has written them already.
  const std::map<KeyFrameId, SE3> moved{{keyframes[0], older_motion}, {keyframes[1], motion}};
  const std::set<MapPointId> solved{points[0], points[1]};
  const SE3 k2 = map.keyFrame(keyframes[2]).T_world_imu, k3 = map.keyFrame(keyframes[3]).T_world_imu;
  const Eigen::Vector3d p1 = map.mapPoint(points[1]).position, p3 = map.mapPoint(points[3]).position;

  const FollowedSolve followed = followSolve(map, moved, solved);
  EXPECT_EQ(followed.keyframes, 2u);
  EXPECT_EQ(followed.points, 2u);
  // 2 follows 1, and 3 follows 2: their poses relative to keyframe 1's new pose are as before.
  EXPECT_LT((map.keyFrame(keyframes[2]).T_world_imu.matrix() - (motion * k2).matrix()).norm(), 1e-12);
  EXPECT_LT((map.keyFrame(keyframes[3]).T_world_imu.matrix() - (motion * k3).matrix()).norm(), 1e-12);
  EXPECT_LT((map.keyFrame(keyframes[3]).velocity - motion.rotation() * Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((map.mapPoint(points[3]).position - motion * p3).norm(), 1e-12);
  // What the solve held is its own: not moved again.
  EXPECT_LT((map.mapPoint(points[1]).position - p1).norm(), 1e-12);
  EXPECT_LT((map.keyFrame(keyframes[1]).T_world_imu.translation() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
}

TEST_F(SolveFollowers, NothingAddedNothingMoved) {
  std::map<KeyFrameId, SE3> moved;
  std::set<MapPointId> solved;
  for (std::size_t k = 0; k < 4; ++k) {
    moved.emplace(keyframes[k], SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 1, 0)));
    solved.insert(points[k]);
  }
  const FollowedSolve followed = followSolve(map, moved, solved);
  EXPECT_EQ(followed.keyframes, 0u);
  EXPECT_EQ(followed.points, 0u);
  EXPECT_EQ(followSolve(map, {}, {}).keyframes, 0u);
  EXPECT_LT((map.keyFrame(keyframes[3]).T_world_imu.translation() - Eigen::Vector3d(3, 0, 0)).norm(), 1e-12);
}

}  // namespace
}  // namespace mvp
