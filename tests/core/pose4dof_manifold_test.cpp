#include "core/variables/pose4dof_manifold.hpp"

#include <gtest/gtest.h>

#include "core/geometry/pose4dof.hpp"
#include "core/geometry/so3.hpp"
#include "core/variables/pose3_manifold.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

Eigen::VectorXd storage(const SE3& pose) {
  Eigen::VectorXd x(7);
  poseToStorage(pose, x.data());
  return x;
}

TEST(Pose4DofManifold, KeepsTheManifoldInvariantsForPosesOfOneTilt) {
  const Pose4DofManifold manifold;
  const Eigen::Matrix3d tilt = so3::exp(Eigen::Vector3d(0.1, -0.05, 0.0));
  const SE3 a(rotationFromYaw(0.7) * tilt, Eigen::Vector3d(1, 2, 3));
  const SE3 b(rotationFromYaw(-2.9) * tilt, Eigen::Vector3d(-1, 0, 1));
  Eigen::VectorXd delta(4);
  delta << 0.3, 1.0, -2.0, 0.5;
  EXPECT_EQ(test::manifoldInvariantFailures(manifold, storage(a), delta, storage(b)), "");
}

TEST(Pose4DofManifold, PlusTurnsAboutWorldZAndKeepsTiltFixed) {
  const Pose4DofManifold manifold;
  const Eigen::Matrix3d tilt = so3::exp(Eigen::Vector3d(0.2, 0.1, 0.0));
  const SE3 a(rotationFromYaw(0.5) * tilt, Eigen::Vector3d(1, 2, 3));
  const double delta[4] = {0.4, 0.1, 0.2, 0.3};
  Eigen::VectorXd moved(7);
  manifold.Plus(storage(a).data(), delta, moved.data());
  const SE3 b = poseFromStorage(moved.data());
  EXPECT_NEAR(yawOf(b.quaternion()), 0.9, 1e-12);
  EXPECT_LT((splitYawTilt(b.rotation()).tilt - splitYawTilt(a.rotation()).tilt).norm(), 1e-12);
  EXPECT_LT((b.translation() - Eigen::Vector3d(1.1, 2.2, 3.3)).norm(), 1e-12);
}

}  // namespace
}  // namespace mvp
