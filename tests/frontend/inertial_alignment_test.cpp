#include "frontend/inertial/inertial_alignment.hpp"

#include <gtest/gtest.h>

#include <map>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/frontend/one_keyframe_map.hpp"

namespace mvp {
namespace {

constexpr double kScale = 2.5;  // metric = kScale x visual
const Eigen::Vector3d kLever(0.02, 0.0, 0.0);

// A visual map of keyframes every 0.25 s from t = 1 s on the analytic walk, at 1/kScale in a frame
// turned away from gravity: camera centres scaled, the metric lever arm kept (as a monocular map has
// them). Each keyframe after the first holds the exact IMU from its predecessor.
struct VisualMap {
  Map map;
  std::vector<KeyFrameId> ids;
  InertialInitResult result;  // what a perfect MAP finds
  explicit VisualMap(int keyframes);
};

VisualMap::VisualMap(int keyframes) {
  const Eigen::Matrix3d R_visual_world = so3::exp(Eigen::Vector3d(0.3, -0.2, 0.7));
  const PreintegrationParams params = PreintegrationParams::fromNoise(test::backToBackRig().imu);
  for (int k = 0; k < keyframes; ++k) {
    const double t = 1.0 + 0.25 * k;
    const SE3 truth = test::bodyStateAt(t).T_world_body;
    const Eigen::Matrix3d R = R_visual_world * truth.rotation();
    const Eigen::Vector3d centre = R_visual_world * (truth.translation() + truth.rotation() * kLever) / kScale;
    KeyFrame kf;
    kf.t = t;
    kf.T_world_imu = SE3(R, centre - R * kLever);
    if (k > 0) {
      kf.previous = ids.back();
      kf.preintegration = std::make_shared<ImuPreintegrator>(params, ImuBias());
      kf.preintegration->integrateSamples(test::imuSamples(t - 0.25, t, 1000.0, ImuBias()), t - 0.25, t);
    }
    ids.push_back(map.addKeyFrame(std::move(kf)));
    result.velocities_visual.push_back(R_visual_world * test::bodyStateAt(t).velocity);
  }
  result.scale = kScale;
  result.R_world_visual = R_visual_world.transpose();
}

TEST(InertialAlignment, PutsTheWindowOnTheMetricGravityAlignedTruth) {
  VisualMap v(5);
  alignMapToInertial(v.map, v.ids, {}, v.result, kLever);
  for (std::size_t k = 0; k < v.ids.size(); ++k) {
    const KeyFrame& kf = v.map.keyFrame(v.ids[k]);
    const test::BodyState truth = test::bodyStateAt(kf.t);
    EXPECT_LT((kf.T_world_imu.translation() - truth.T_world_body.translation()).norm(), 1e-9) << "keyframe " << k;
    EXPECT_LT(so3::log(kf.T_world_imu.rotation().transpose() * truth.T_world_body.rotation()).norm(), 1e-9);
    EXPECT_LT((kf.velocity - truth.velocity).norm(), 1e-9);
  }
}

TEST(InertialAlignment, AKeyFrameAfterTheWindowTakesTheImuPredictionNotItsTrackedPose) {
  VisualMap v(6);
  const KeyFrameId newest = v.ids.back();
  // Tracked on a failing frame: 20 map units off, turned, and with a velocity of the visual map's units.
  KeyFrame& tracked = v.map.keyFrame(newest);
  tracked.T_world_imu = SE3(so3::exp(Eigen::Vector3d(0.0, 0.0, 1.0)) * tracked.T_world_imu.rotation(),
                            tracked.T_world_imu.translation() + Eigen::Vector3d(20.0, -5.0, 1.0));
  tracked.velocity = Eigen::Vector3d(30.0, 0.0, 0.0);
  const std::vector<KeyFrameId> window(v.ids.begin(), v.ids.end() - 1);
  v.result.velocities_visual.pop_back();
  alignMapToInertial(v.map, window, {newest}, v.result, kLever);
  const KeyFrame& kf = v.map.keyFrame(newest);
  const test::BodyState truth = test::bodyStateAt(kf.t);
  // Exact IMU over 0.25 s from an exact state: the prediction is the truth to the integration's error.
  EXPECT_LT((kf.T_world_imu.translation() - truth.T_world_body.translation()).norm(), 1e-3);
  EXPECT_LT(so3::log(kf.T_world_imu.rotation().transpose() * truth.T_world_body.rotation()).norm(), 1e-4);
  EXPECT_LT((kf.velocity - truth.velocity).norm(), 1e-2);
}

TEST(InertialAlignment, ScalesAndLevelsEveryMapPoint) {
  test::OneKeyFrameMap scene;
  InertialInitResult result;
  result.scale = kScale;
  result.R_world_visual = so3::exp(Eigen::Vector3d(0.3, -0.2, 0.7));
  result.velocities_visual = {Eigen::Vector3d::Zero()};
  const KeyFrameId id = scene.map.keyFrames().begin()->first;
  std::map<MapPointId, Eigen::Vector3d> before;
  for (const auto& [point, p] : scene.map.mapPoints()) before[point] = p.position;
  ASSERT_FALSE(before.empty());
  alignMapToInertial(scene.map, {id}, {}, result, kLever);
  for (const auto& [point, p] : scene.map.mapPoints()) {
    EXPECT_LT((p.position - result.R_world_visual * (kScale * before.at(point))).norm(), 1e-12);
  }
}

TEST(InertialAlignment, RefusesAWindowOtherThanTheOneSolved) {
  VisualMap v(4);
  v.result.velocities_visual.pop_back();
  EXPECT_THROW(alignMapToInertial(v.map, v.ids, {}, v.result, kLever), Error);
}

}  // namespace
}  // namespace mvp
