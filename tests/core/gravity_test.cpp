#include "core/geometry/gravity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"
#include "core/geometry/so3.hpp"

namespace mvp {
namespace {

constexpr double kGravity = 9.81;

TEST(Gravity, SpecificForceMapsToWorldUpWithZeroYaw) {
  for (const Eigen::Vector3d& rotation_vector :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, -0.2, 1.5), Eigen::Vector3d(0, -std::numbers::pi / 2, 0),
        Eigen::Vector3d(2.0, 0.5, -0.3)}) {
    const Eigen::Matrix3d R_world_imu_true = so3::exp(rotation_vector);
    // At rest the accelerometer reads +g along world up, expressed in the IMU frame.
    const Eigen::Vector3d specific_force = R_world_imu_true.transpose() * Eigen::Vector3d(0, 0, kGravity);
    const Eigen::Matrix3d R = gravityAlignedRotation(specific_force);
    EXPECT_LT((R * specific_force.normalized() - Eigen::Vector3d::UnitZ()).norm(), 1e-14);
    EXPECT_NEAR(yawOf(R), 0.0, 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    // Up to yaw, it is the true orientation.
    EXPECT_LT((rotationFromYaw(yawOf(R_world_imu_true)) * R - R_world_imu_true).norm(), 1e-13);
  }
}

TEST(Gravity, LevelImuGivesIdentity) {
  EXPECT_LT((gravityAlignedRotation(Eigen::Vector3d(0, 0, kGravity)) - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(Gravity, UpsideDownImuStillMapsForceToUp) {
  const Eigen::Vector3d specific_force(0, 0, -kGravity);
  const Eigen::Matrix3d R = gravityAlignedRotation(specific_force);
  EXPECT_LT((R * specific_force.normalized() - Eigen::Vector3d::UnitZ()).norm(), 1e-14);
}

TEST(Gravity, GivenYawIsApplied) {
  const Eigen::Vector3d specific_force(1.0, -2.0, 9.5);
  const Eigen::Matrix3d R = gravityAlignedRotation(specific_force, 1.2);
  EXPECT_NEAR(yawOf(R), 1.2, 1e-14);
  EXPECT_LT((R * specific_force.normalized() - Eigen::Vector3d::UnitZ()).norm(), 1e-14);
}

TEST(Gravity, ZeroOrNonFiniteForceThrows) {
  EXPECT_THROW(gravityAlignedRotation(Eigen::Vector3d::Zero()), Error);
  EXPECT_THROW(gravityAlignedRotation(Eigen::Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 9.8)), Error);
}

TEST(Gravity, AngleBetweenDirections) {
  EXPECT_NEAR(angleBetweenDirections(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 5)), 0.0, 1e-15);
  EXPECT_NEAR(angleBetweenDirections(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(angleBetweenDirections(Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()), std::numbers::pi, 1e-15);
  // A micro-radian tilt, where acos of the dot product would lose half the digits.
  const Eigen::Vector3d tilted = so3::exp(Eigen::Vector3d(1e-6, 0, 0)) * Eigen::Vector3d(0, 0, kGravity);
  EXPECT_NEAR(angleBetweenDirections(Eigen::Vector3d(0, 0, kGravity), tilted), 1e-6, 1e-15);
}

}  // namespace
}  // namespace mvp
