#include "factors/pose_prior_4dof_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(PosePrior4DofFactor, IgnoresTiltAndHasCorrectJacobians) {
  const SE3 pose = test::bodyStateAt(3.0).T_world_body;  // tilted
  const PosePrior4DofFactor factor(X(0), Pose4Dof::fromSE3(pose), 0.01, 0.02);
  Values values;
  values.insertPose(X(0), pose, true);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-10);
  values.setPose(X(0), SE3(rotationFromYaw(0.05), Eigen::Vector3d(0.1, 0.0, -0.2)) * pose);
  const Eigen::VectorXd r = test::evaluateFactor(factor, values);
  EXPECT_NEAR(r[0], 0.05 / 0.01, 1e-8);
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-6);
}

TEST(PosePrior4DofFactor, FromYamlAndErrors) {
  const Config good = Config::fromString(
      "type: pose_prior_4dof\nkeys: [X2]\nparams: {yaw: 1.0, t: [0, 1, 0], sigma_yaw: 0.01, sigma_translation: 0.1}\n",
      "g.yaml");
  EXPECT_EQ(createFactor(good.root())->keys()[0], X(2));
  EXPECT_THROW(PosePrior4DofFactor(X(0), Pose4Dof{0.0, Eigen::Vector3d(0, NAN, 0)}, 0.1, 0.1), Error);
}

}  // namespace
}  // namespace mvp
