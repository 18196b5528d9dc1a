#include "backend/factor_error.hpp"

#include <gtest/gtest.h>

#include "factors/bias_prior_factor.hpp"
#include "factors/reprojection_factor.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"

namespace mvp {
namespace {

TEST(FactorError, IsTheWhitenedSquaredResidual) {
  Values values;
  ImuBias bias;
  bias.accel = Eigen::Vector3d(0.3, 0.0, -0.4);
  values.insertBias(B(0), bias);
  const BiasPriorFactor prior(B(0), ImuBias(), 0.01, 0.1);
  EXPECT_NEAR(*whitenedSquaredError(prior, values), 9.0 + 16.0, 1e-12);
}

TEST(FactorError, IsEmptyWhenThePointDoesNotProject) {
  const Rig rig = test::backToBackRig();
  Values values;
  values.insertPose(X(0), SE3());
  values.insertPoint(L(1), Eigen::Vector3d(-5.0, 0.0, 0.0));  // straight behind cam0 (it looks along +x)
  const ReprojectionFactor behind(X(0), L(1), rig.camera(0), Eigen::Vector2d(360, 360), 1.0);
  EXPECT_FALSE(whitenedSquaredError(behind, values).has_value());
}

}  // namespace
}  // namespace mvp
