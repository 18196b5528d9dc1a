#include "factors/plane_alignment_factor.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(PlaneAlignmentFactor, ZeroWhenAlignedAndCorrectJacobians) {
  Values values;
  values.insertVerticalPlane(W(0), VerticalPlane{0.4, 2.0});
  values.insertVerticalPlane(F(0), VerticalPlane{0.4, 2.0});
  const PlaneAlignmentFactor factor(W(0), F(0), 1e-3, 1e-2);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-12);
  values.insertVerticalPlane(W(1), VerticalPlane{0.45, 2.3});
  const PlaneAlignmentFactor off(W(1), F(0), 1e-3, 1e-2);
  const Eigen::VectorXd r = test::evaluateFactor(off, values);
  EXPECT_NEAR(r[0], 0.05 / 1e-3, 1e-6);
  EXPECT_NEAR(r[1], 0.3 / 1e-2, 1e-6);
  EXPECT_CORRECT_FACTOR_JACOBIANS(off, values, 1e-6);
}

TEST(PlaneAlignmentFactor, AzimuthIsComparedOnTheCircle) {
  Values values;
  values.insertVerticalPlane(W(0), VerticalPlane{std::numbers::pi - 0.01, 1.0});
  values.insertVerticalPlane(F(0), VerticalPlane{-std::numbers::pi + 0.01, 1.0});
  const PlaneAlignmentFactor factor(W(0), F(0), 1.0, 1.0);
  EXPECT_NEAR(test::evaluateFactor(factor, values)[0], -0.02, 1e-12);
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-6);
}

TEST(PlaneAlignmentFactor, FromYamlWithDefaultsAndBadSigma) {
  const Config good = Config::fromString("type: plane_alignment\nkeys: [W0, F3]\n", "g.yaml");
  EXPECT_EQ(createFactor(good.root())->type(), "plane_alignment");
  const Config bad = Config::fromString("type: plane_alignment\nkeys: [W0, F3]\nparams: {sigma_angle: -1}\n", "g.yaml");
  EXPECT_THROW(createFactor(bad.root()), Error);
  const Config one_key = Config::fromString("type: plane_alignment\nkeys: [W0]\n", "g.yaml");
  EXPECT_THROW(createFactor(one_key.root()), Error);
}

}  // namespace
}  // namespace mvp
