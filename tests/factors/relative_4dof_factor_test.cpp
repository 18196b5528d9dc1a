#include "factors/relative_4dof_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(Relative4DofFactor, ZeroForTheMeasuredPosesAndInvariantToACommonCorrection) {
  const SE3 a = test::bodyStateAt(1.0).T_world_body, b = test::bodyStateAt(1.8).T_world_body;
  const Relative4DofFactor factor(X(0), X(1), Relative4DofFactor::relativeOf(a, b), 0.01, 0.05);
  Values values;
  values.insertPose(X(0), a, true);
  values.insertPose(X(1), b, true);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-10);
  const Pose4Dof correction{-1.1, Eigen::Vector3d(3.0, 1.0, -0.5)};
  values.setPose(X(0), applyCorrection(correction, a));
  values.setPose(X(1), applyCorrection(correction, b));
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-9);
}

TEST(Relative4DofFactor, JacobiansOn4DofAnd6DofManifolds) {
  const SE3 a = test::bodyStateAt(1.0).T_world_body, b = test::bodyStateAt(1.8).T_world_body;
  const Relative4DofFactor factor(X(0), X(1), Pose4Dof{0.3, Eigen::Vector3d(0.5, -0.2, 0.1)}, 0.01, 0.05);
  for (bool four_dof : {true, false}) {
    Values values;
    values.insertPose(X(0), a, four_dof);
    values.insertPose(X(1), b, four_dof);
    EXPECT_GT(test::evaluateFactor(factor, values).norm(), 1.0);
    EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-6);
  }
}

TEST(Relative4DofFactor, FromYamlAndErrors) {
  const Config good = Config::fromString(
      "type: relative_4dof\nkeys: [X0, X1]\nparams: {yaw: 0.1, t: [1, 0, 0], sigma_yaw: 0.01, sigma_translation: 0.1}\n",
      "g.yaml");
  EXPECT_EQ(createFactor(good.root())->keys()[1], X(1));
  const Config same_key = Config::fromString(
      "type: relative_4dof\nkeys: [X0, X0]\nparams: {yaw: 0.1, t: [1, 0, 0], sigma_yaw: 0.01, sigma_translation: 0.1}\n",
      "g.yaml");
  EXPECT_THROW(createFactor(same_key.root()), Error);
  EXPECT_THROW(Relative4DofFactor(X(0), X(1), Pose4Dof{NAN, Eigen::Vector3d::Zero()}, 0.1, 0.1), Error);
}

}  // namespace
}  // namespace mvp
