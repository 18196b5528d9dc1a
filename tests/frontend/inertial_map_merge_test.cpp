#include "frontend/merging/inertial_map_merge.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"

namespace mvp {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

// The new map's frame: the old one turned by 0.7 rad about z and shifted (what a restart gives).
const Pose4Dof kNewFromOld{0.7, Eigen::Vector3d(3.0, -2.0, 0.4)};

TEST(InertialMapMerge, RecoversTheTransformBetweenTheMapsAcrossALoss) {
  const double lost_at = 2.0, found_at = 3.5;  // 1.5 s without tracking
  const auto samples = test::imuSamples(lost_at - 0.1, found_at + 0.1, 1000.0, ImuBias());
  const SE3 first_in_new = applyCorrection(kNewFromOld, test::navStateAt(found_at).pose());
  const Pose4Dof oldFromNew =
      inertialMergeTransform(test::navStateAt(lost_at), ImuBias(), samples, first_in_new, found_at, kGravity);
  const Pose4Dof expected = kNewFromOld.inverse();
  EXPECT_NEAR(wrapAngle(oldFromNew.yaw - expected.yaw), 0.0, 1e-4);
  EXPECT_LT((oldFromNew.t - expected.t).norm(), 0.005);
  // Applied to the new map's keyframe it lands on the truth in the old frame.
  const SE3 merged = applyCorrection(oldFromNew, first_in_new);
  EXPECT_LT((merged.translation() - test::navStateAt(found_at).p_world).norm(), 0.005);
}

TEST(InertialMapMerge, AnAccelerometerBiasErrorCostsHalfATSquared) {
  const double lost_at = 2.0, found_at = 3.0;
  ImuBias true_bias;
  true_bias.accel = Eigen::Vector3d(0.02, 0.0, 0.0);
  const auto samples = test::imuSamples(lost_at, found_at, 1000.0, true_bias);
  const SE3 first_in_new = applyCorrection(kNewFromOld, test::navStateAt(found_at).pose());
  // Merging with a zero bias estimate: the position error is about 0.5 * 0.02 * 1^2 = 1 cm.
  const Pose4Dof oldFromNew =
      inertialMergeTransform(test::navStateAt(lost_at), ImuBias(), samples, first_in_new, found_at, kGravity);
  const double error = (oldFromNew.t - kNewFromOld.inverse().t).norm();
  EXPECT_GT(error, 0.005);
  EXPECT_LT(error, 0.02);
}

TEST(InertialMapMerge, SamplesMustCoverTheLostInterval) {
  const auto samples = test::imuSamples(2.0, 2.5, 1000.0, ImuBias());
  EXPECT_THROW(deadReckonTo(test::navStateAt(2.0), ImuBias(), samples, 3.0, kGravity), Error);
  EXPECT_THROW(deadReckonTo(test::navStateAt(2.2), ImuBias(), samples, 2.1, kGravity), Error);
  const NavState same = deadReckonTo(test::navStateAt(2.0), ImuBias(), samples, 2.0, kGravity);
  EXPECT_LT((same.p_world - test::navStateAt(2.0).p_world).norm(), 1e-12);
}

TEST(InertialMapMerge, MovesTheWholeMapRigidly) {
  Map map;
  KeyFrame kf;
  kf.T_world_imu = SE3(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix(), Eigen::Vector3d(1, 2, 0.5));
  kf.velocity = Eigen::Vector3d(1, 0, 0);
  kf.plan_prior = KeyFrame::PlanPrior{kf.T_world_imu, {Eigen::Vector3d::UnitX()}};
  const KeyFrameId id = map.addKeyFrame(kf);
  const Pose4Dof move{M_PI / 2, Eigen::Vector3d(10, 0, 1)};
  moveMapRigidly(map, move);
  const KeyFrame& moved = map.keyFrame(id);
  EXPECT_LT((moved.T_world_imu.translation() - Eigen::Vector3d(8, 1, 1.5)).norm(), 1e-12);
  EXPECT_LT((moved.velocity - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  EXPECT_LT((moved.plan_prior->normals[0] - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  EXPECT_LT((moved.plan_prior->target.translation() - moved.T_world_imu.translation()).norm(), 1e-12);
  // Roll and pitch stay: the rotation only gains the yaw.
  EXPECT_NEAR(wrapAngle(yawOf(moved.T_world_imu.rotation()) - yawOf(kf.T_world_imu.rotation()) - M_PI / 2), 0.0, 1e-9);
  EXPECT_NEAR((moved.T_world_imu.rotation() * Eigen::Vector3d::UnitZ()).z(),
              (kf.T_world_imu.rotation() * Eigen::Vector3d::UnitZ()).z(), 1e-12);
}

}  // namespace
}  // namespace mvp
