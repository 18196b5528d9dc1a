#include "factors/bias_prior_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(BiasPriorFactor, WhitensTheDistanceFromThePrior) {
  ImuBias prior;
  prior.gyro = Eigen::Vector3d(0.001, 0.0, -0.002);
  Values values;
  values.insertBias(B(3), prior);
  const BiasPriorFactor factor(B(3), prior, 0.01, 0.1);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-15);
  ImuBias off = prior;
  off.accel.z() += 0.05;
  values.setBias(B(3), off);
  EXPECT_NEAR(test::evaluateFactor(factor, values)[5], 0.5, 1e-12);
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-8);
}

TEST(BiasPriorFactor, FromYamlAndErrors) {
  const Config config = Config::fromString(
      "type: bias_prior\nkeys: [B0]\nparams: {prior: {accel: [0, 0, 0.1]}, sigma_gyro: 0.01, sigma_accel: 0.1}\n",
      "g.yaml");
  const auto factor = createFactor(config.root());
  Values values;
  values.insertBias(B(0), ImuBias());
  EXPECT_NEAR(test::evaluateFactor(*factor, values)[5], -1.0, 1e-12);
  const Config bad = Config::fromString(
      "type: bias_prior\nkeys: [B0]\nparams: {prior: {accel: [0, 0]}, sigma_gyro: 0.01, sigma_accel: 0.1}\n", "g.yaml");
  EXPECT_THROW(createFactor(bad.root()), Error);
  EXPECT_THROW(BiasPriorFactor(B(0), ImuBias(), 0.0, 0.1), Error);
}

}  // namespace
}  // namespace mvp
