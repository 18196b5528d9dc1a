#include "factors/pose_prior_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/geometry/so3.hpp"
#include "core/config/config.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(PosePriorFactor, ZeroAtTargetEqualsManifoldMinusAndCorrectJacobians) {
  const SE3 target = test::bodyStateAt(3.0).T_world_body;
  const PosePriorFactor factor(X(0), target, 0.1, 0.2);
  Values values;
  values.insertPose(X(0), target);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-12);
  Vector6d xi;
  xi << 0.01, -0.02, 0.03, 0.1, 0.2, -0.1;
  values.setPose(X(0), target * SE3(so3::exp(xi.head<3>()), xi.tail<3>()));
  const Eigen::VectorXd r = test::evaluateFactor(factor, values);
  EXPECT_LT((r.head<3>() * 0.1 - xi.head<3>()).norm(), 1e-9);
  EXPECT_LT((r.tail<3>() * 0.2 - xi.tail<3>()).norm(), 1e-9);
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-6);
}

TEST(PosePriorFactor, FromYamlAndErrors) {
  const Config good = Config::fromString(
      "type: pose_prior\nkeys: [X0]\nparams: {target: {q: [0, 0, 0, 1], t: [0, 0, 0]}, sigma_rotation: 0.01, "
      "sigma_translation: 0.01}\n",
      "g.yaml");
  EXPECT_EQ(createFactor(good.root())->type(), "pose_prior");
  const Config missing = Config::fromString(
      "type: pose_prior\nkeys: [X0]\nparams: {target: {q: [0, 0, 0, 1], t: [0, 0, 0]}, sigma_rotation: 0.01}\n", "g.yaml");
  EXPECT_THROW(createFactor(missing.root()), Error);
  EXPECT_THROW(PosePriorFactor(X(0), SE3(), NAN, 1.0), Error);
}

}  // namespace
}  // namespace mvp
