#include "core/geometry/pose4dof.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/geometry/so3.hpp"

namespace mvp {
namespace {

constexpr double kPi = std::numbers::pi;

// A pure tilt: a rotation about a horizontal axis, which has zero yaw by definition.
Eigen::Matrix3d tilt(double about_x, double about_y) { return so3::exp(Eigen::Vector3d(about_x, about_y, 0.0)); }

// Direction of world "up" seen from the body: what roll and pitch determine.
Eigen::Vector3d upInBody(const Eigen::Matrix3d& R_world_body) { return R_world_body.transpose().col(2); }

TEST(Pose4Dof, WrapAngleIntoMinusPiToPi) {
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrapAngle(2 * kPi + 0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrapAngle(-kPi - 0.5), kPi - 0.5, 1e-15);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(kPi), kPi, 1e-15);
}

TEST(Pose4Dof, YawOfPureYawRotation) {
  for (double yaw : {0.0, 0.3, -1.2, 3.0, -3.1}) {
    EXPECT_NEAR(yawOf(rotationFromYaw(yaw)), yaw, 1e-14);
  }
}

TEST(Pose4Dof, YawOfTiltedRotationIgnoresTheTilt) {
  for (double yaw : {0.0, 0.7, -2.5}) {
    const Eigen::Matrix3d R = rotationFromYaw(yaw) * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -2, 0).normalized()).toRotationMatrix();
    EXPECT_NEAR(yawOf(R), yaw, 1e-14);
  }
}

TEST(Pose4Dof, YawIsWellDefinedWhenABodyAxisPointsUp) {
  // An IMU mounted with x up: ZYX Euler yaw is singular here, the swing-twist yaw is not.
  const Eigen::Matrix3d x_up = tilt(0.0, -kPi / 2);
  ASSERT_LT((x_up * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  for (double yaw : {0.0, 1.0, -2.0}) {
    EXPECT_NEAR(yawOf(rotationFromYaw(yaw) * x_up), yaw, 1e-14);
  }
}

TEST(Pose4Dof, LeftYawRotationAddsToTheYaw) {
  const Eigen::Matrix3d R = so3::exp(Eigen::Vector3d(0.3, -0.5, 1.0));
  EXPECT_NEAR(wrapAngle(yawOf(rotationFromYaw(0.8) * R) - yawOf(R)), 0.8, 1e-14);
}

TEST(Pose4Dof, SplitYawTiltRecomposesAndTiltHasNoYaw) {
  const Eigen::Matrix3d R = so3::exp(Eigen::Vector3d(-0.4, 0.2, 2.2));
  const YawTilt split = splitYawTilt(R);
  EXPECT_LT((rotationFromYaw(split.yaw) * split.tilt - R).norm(), 1e-14);
  EXPECT_NEAR(yawOf(split.tilt), 0.0, 1e-14);
  // The tilt turns about a horizontal axis.
  EXPECT_NEAR(so3::log(split.tilt).z(), 0.0, 1e-14);
  EXPECT_LT((upInBody(split.tilt) - upInBody(R)).norm(), 1e-14);
}

TEST(Pose4Dof, ToSE3ComposeAndInverseMatchSE3) {
  const Pose4Dof a{0.7, Eigen::Vector3d(1, 2, 3)};
  const Pose4Dof b{-2.9, Eigen::Vector3d(-0.5, 0.4, 1.5)};
  EXPECT_LT((a.compose(b).toSE3().matrix() - (a.toSE3() * b.toSE3()).matrix()).norm(), 1e-13);
  EXPECT_LT((a.inverse().toSE3().matrix() - a.toSE3().inverse().matrix()).norm(), 1e-13);
  const Pose4Dof identity = a.compose(a.inverse());
  EXPECT_NEAR(identity.yaw, 0.0, 1e-15);
  EXPECT_LT(identity.t.norm(), 1e-14);
  EXPECT_NEAR(a.compose(b).yaw, wrapAngle(0.7 - 2.9), 1e-15);
}

TEST(Pose4Dof, FromSE3KeepsYawAndTranslation) {
  const SE3 T(rotationFromYaw(1.1) * tilt(0.1, -0.2), Eigen::Vector3d(4, 5, 6));
  const Pose4Dof p = Pose4Dof::fromSE3(T);
  EXPECT_NEAR(p.yaw, 1.1, 1e-14);
  EXPECT_TRUE(p.t.isApprox(Eigen::Vector3d(4, 5, 6)));
}

TEST(Pose4Dof, CorrectionKeepsRollAndPitch) {
  const SE3 T(rotationFromYaw(0.4) * tilt(0.2, -0.3), Eigen::Vector3d(1, 0, 2));
  const Pose4Dof correction{-1.3, Eigen::Vector3d(0.5, -0.2, 0.1)};
  const SE3 corrected = applyCorrection(correction, T);
  EXPECT_LT((upInBody(corrected.rotation()) - upInBody(T.rotation())).norm(), 1e-14);
  EXPECT_NEAR(yawOf(corrected.rotation()), wrapAngle(0.4 - 1.3), 1e-14);
  EXPECT_LT((corrected.translation() - (rotationFromYaw(-1.3) * T.translation() + correction.t)).norm(), 1e-14);
}

}  // namespace
}  // namespace mvp
