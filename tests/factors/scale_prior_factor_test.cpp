#include "factors/scale_prior_factor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(ScalePriorFactor, WhitensTheLogOfTheScaleRatio) {
  Values values;
  values.insertScale(S(0), 2.0);
  const ScalePriorFactor at_prior(S(0), 2.0, 0.3);
  EXPECT_LT(test::evaluateFactor(at_prior, values).norm(), 1e-15);
  values.data(S(0))[0] = 2.0 * std::exp(0.15);
  EXPECT_NEAR(test::evaluateFactor(at_prior, values)[0], 0.5, 1e-12);
  EXPECT_CORRECT_FACTOR_JACOBIANS(at_prior, values, 1e-8);
}

TEST(ScalePriorFactor, FromYamlAndErrors) {
  const Config config = Config::fromString("type: scale_prior\nkeys: [S0]\nparams: {log_sigma: 0.5}\n", "g.yaml");
  const auto factor = createFactor(config.root());
  Values values;
  values.insertScale(S(0), std::exp(1.0));
  EXPECT_NEAR(test::evaluateFactor(*factor, values)[0], 2.0, 1e-12);
  const Config bad = Config::fromString("type: scale_prior\nkeys: [S0]\nparams: {prior: -1, log_sigma: 0.5}\n", "g.yaml");
  EXPECT_THROW(createFactor(bad.root()), Error);
  EXPECT_THROW(ScalePriorFactor(S(0), 1.0, 0.0), Error);
}

}  // namespace
}  // namespace mvp
