#include "frontend/slam/plan_correction.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/camera/kannala_brandt.hpp"

namespace mvp {
namespace {

Rig oneCameraRig() {
  Rig rig;
  RigCamera camera;
  camera.name = "cam0";
  camera.model = std::make_shared<KannalaBrandt>(640, 640, std::array<double, 4>{200, 200, 320, 320},
                                                 std::array<double, 4>{0, 0, 0, 0});
  rig.cameras.push_back(camera);
  return rig;
}

KeyFrame keyFrameAt(double x, std::optional<KeyFrameId> previous) {
  KeyFrame kf;
  kf.T_world_imu = SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 0, 0));
  kf.velocity = Eigen::Vector3d(1.0, 0.0, 0.0);
  kf.previous = previous;
  CameraFeatures f;
  f.camera = 0;
  f.descriptors = cv::Mat(2, 32, CV_8UC1, cv::Scalar(0));
  for (int k = 0; k < 2; ++k) {
    f.keypoints.emplace_back(100.f + k, 100.f, 31.f);
    f.bearings.push_back(Eigen::Vector3d::UnitZ());
  }
  kf.cameras.push_back(f);
  return kf;
}

SE3 yawAndShift(double yaw, const Eigen::Vector3d& t) {
  return SE3(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(), t);
}

// Three keyframes a, b, c; point p seen by a only, q by a and b, r by c.
struct Scene {
  Rig rig = oneCameraRig();
  Map map{1};
  KeyFrameId a, b, c;
  MapPointId p, q, r;
  Scene() {
    a = map.addKeyFrame(keyFrameAt(0.0, std::nullopt));
    b = map.addKeyFrame(keyFrameAt(1.0, a));
    c = map.addKeyFrame(keyFrameAt(2.0, b));
    p = map.addMapPoint(Eigen::Vector3d(0, 0, 4), {a, 0, 0}, rig);
    q = map.addMapPoint(Eigen::Vector3d(1, 0, 4), {a, 0, 1}, rig);
    map.addObservation(q, {b, 0, 0});
    r = map.addMapPoint(Eigen::Vector3d(2, 0, 4), {c, 0, 0}, rig);
  }
};

TEST(PlanCorrection, KeyframesVelocitiesAndPointsMoveWithTheirNewestObserver) {
  Scene s;
  const SE3 delta_b = yawAndShift(0.1, Eigen::Vector3d(0.0, 0.2, 0.0));
  PlanCorrectionMessage correction;
  correction.map = 1;
  correction.keyframes.push_back({s.b, s.map.keyFrame(s.b).T_world_imu, delta_b * s.map.keyFrame(s.b).T_world_imu});
  correction.priors.push_back({s.b, delta_b * s.map.keyFrame(s.b).T_world_imu, {Eigen::Vector3d::UnitY()}});
  const Eigen::Vector3d p_before = s.map.mapPoint(s.p).position, q_before = s.map.mapPoint(s.q).position,
                        r_before = s.map.mapPoint(s.r).position;
  const SE3 c_before = s.map.keyFrame(s.c).T_world_imu;

  const PlanCorrectionSummary summary = applyPlanCorrection(s.map, correction);
  EXPECT_EQ(summary.keyframes_moved, 2u);  // b, and c after it
  EXPECT_EQ(summary.points_moved, 2u);     // q (newest observer b) and r (c)
  EXPECT_EQ(summary.priors_set, 1u);
  ASSERT_TRUE(summary.newest_delta);
  EXPECT_LT((s.map.keyFrame(s.a).T_world_imu.translation()).norm(), 1e-12);  // before the correction: kept
  EXPECT_LT((s.map.keyFrame(s.c).T_world_imu.translation() - (delta_b * c_before).translation()).norm(), 1e-12);
  EXPECT_LT((s.map.keyFrame(s.b).velocity - delta_b.rotation() * Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((s.map.mapPoint(s.p).position - p_before).norm(), 1e-12);
  EXPECT_LT((s.map.mapPoint(s.q).position - delta_b * q_before).norm(), 1e-12);
  EXPECT_LT((s.map.mapPoint(s.r).position - delta_b * r_before).norm(), 1e-12);
  ASSERT_TRUE(s.map.keyFrame(s.b).plan_prior);
  EXPECT_FALSE(s.map.keyFrame(s.a).plan_prior);
}

TEST(PlanCorrection, ASecondWallAddsItsNormalAndAParallelOneReplacesIt) {
  Scene s;
  const SE3 pose = s.map.keyFrame(s.b).T_world_imu;
  PlanCorrectionMessage correction;
  correction.map = 1;
  correction.keyframes.push_back({s.b, pose, pose});
  correction.priors.push_back({s.b, pose, {Eigen::Vector3d::UnitY()}});
  applyPlanCorrection(s.map, correction);
  correction.priors.front().normals = {Eigen::Vector3d::UnitX()};
  applyPlanCorrection(s.map, correction);
  EXPECT_EQ(s.map.keyFrame(s.b).plan_prior->normals.size(), 2u);
  correction.priors.front().normals = {-Eigen::Vector3d::UnitY()};  // the same wall axis again
  applyPlanCorrection(s.map, correction);
  EXPECT_EQ(s.map.keyFrame(s.b).plan_prior->normals.size(), 2u);
}

TEST(PlanCorrection, AKeyFrameOnceCorrectedByAnExteriorWallStaysAnExteriorOne) {
  Scene s;
  const SE3 pose = s.map.keyFrame(s.b).T_world_imu;
  PlanCorrectionMessage correction;
  correction.map = 1;
  correction.keyframes.push_back({s.b, pose, pose});
  correction.priors.push_back({s.b, pose, {Eigen::Vector3d::UnitY()}, false});
  applyPlanCorrection(s.map, correction);
  EXPECT_FALSE(s.map.keyFrame(s.b).plan_prior->exterior);
  correction.priors.front() = {s.b, pose, {Eigen::Vector3d::UnitX()}, true};
  applyPlanCorrection(s.map, correction);
  EXPECT_TRUE(s.map.keyFrame(s.b).plan_prior->exterior);
  correction.priors.front() = {s.b, pose, {Eigen::Vector3d::UnitY()}, false};  // then an interior one again
  applyPlanCorrection(s.map, correction);
  EXPECT_TRUE(s.map.keyFrame(s.b).plan_prior->exterior);
}

TEST(PlanCorrection, ACorrectionForAnotherMapIsIgnored) {
  Scene s;
  PlanCorrectionMessage correction;
  correction.map = 2;
  correction.keyframes.push_back({s.b, SE3(), yawAndShift(0.0, Eigen::Vector3d(5, 0, 0))});
  EXPECT_FALSE(applyPlanCorrection(s.map, correction).newest_delta);
  EXPECT_NEAR(s.map.keyFrame(s.b).T_world_imu.translation().x(), 1.0, 1e-12);
}

}  // namespace
}  // namespace mvp
