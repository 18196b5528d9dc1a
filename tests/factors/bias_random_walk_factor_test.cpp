#include "factors/bias_random_walk_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(BiasRandomWalkFactor, WhitensByTheRandomWalkOverDt) {
  Values values;
  ImuBias a, b;
  a.gyro = Eigen::Vector3d(0.01, 0.0, 0.0);
  b = a;
  values.insertBias(B(0), a);
  values.insertBias(B(1), b);
  const BiasRandomWalkFactor factor(B(0), B(1), 0.25, 1e-4, 1e-3);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-15);
  b.accel.y() = 1e-3;
  values.setBias(B(1), b);
  EXPECT_NEAR(test::evaluateFactor(factor, values)[4], 1e-3 / (1e-3 * 0.5), 1e-9);
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-8);
}

TEST(BiasRandomWalkFactor, NoiseFromTheRigOrParamsAndErrors) {
  const Rig rig = test::backToBackRig();
  const Config from_rig = Config::fromString("type: bias_random_walk\nkeys: [B0, B1]\nparams: {dt: 0.1}\n", "g.yaml");
  EXPECT_EQ(createFactor(from_rig.root(), FactorContext{&rig})->type(), "bias_random_walk");
  EXPECT_THROW(createFactor(from_rig.root()), Error);  // no rig and no random walks
  EXPECT_THROW(BiasRandomWalkFactor(B(0), B(1), 0.0, 1e-4, 1e-3), Error);
}

}  // namespace
}  // namespace mvp
