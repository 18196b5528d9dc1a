#include "factors/plan_prior_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/geometry/pose4dof.hpp"
#include "core/config/config.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(PlanPriorFactor, InformationIsAnisotropicAcrossTheWalls) {
  const Eigen::Vector3d n(1.0, 0.0, 0.0);
  const PlanPriorFactor factor(X(0), SE3(), {n}, PlanPriorWeights::propagation());
  const Eigen::Matrix3d info = factor.translationInformation();
  EXPECT_NEAR(info(0, 0), 1e4 + 1.0, 1e-9);
  EXPECT_NEAR(info(1, 1), 1.0, 1e-12);
  EXPECT_NEAR(info(2, 2), 1.0, 1e-12);
  const PlanPriorFactor corner(X(0), SE3(), {n, Eigen::Vector3d(0, 2.0, 0)}, PlanPriorWeights::localBundleAdjustment());
  EXPECT_NEAR(corner.translationInformation()(1, 1), 1e4 + 50.0, 1e-9);  // normals are normalized
}

TEST(PlanPriorFactor, ResidualWeightsAcrossAndAlongTheWall) {
  const SE3 target = test::bodyStateAt(0.5).T_world_body;
  const PlanPriorFactor factor(X(0), target, {Eigen::Vector3d::UnitX()}, PlanPriorWeights::propagation());
  Values values;
  values.insertPose(X(0), target, true);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-12);
  values.setPose(X(0), SE3(target.quaternion(), target.translation() + Eigen::Vector3d(0.01, 0, 0)));
  const double across = test::evaluateFactor(factor, values).norm();
  values.setPose(X(0), SE3(target.quaternion(), target.translation() + Eigen::Vector3d(0, 0.01, 0)));
  const double along = test::evaluateFactor(factor, values).norm();
  EXPECT_NEAR(across / along, std::sqrt(1e4 + 1.0), 1e-6);
}

TEST(PlanPriorFactor, JacobiansOnBothPoseManifolds) {
  const SE3 target = test::bodyStateAt(0.5).T_world_body;
  const PlanPriorFactor factor(X(0), target, {Eigen::Vector3d(0.6, 0.8, 0)}, PlanPriorWeights::localBundleAdjustment());
  for (bool four_dof : {true, false}) {
    Values values;
    values.insertPose(X(0), SE3(rotationFromYaw(0.1), Eigen::Vector3d(0.2, 0.1, -0.1)) * target, four_dof);
    EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-6);
  }
}

TEST(PlanPriorFactor, YamlProfilesDefaultsAndOverrides) {
  const Config config = Config::fromString(
      "type: plan_prior\nkeys: [X4]\nparams:\n  target: {q: [0, 0, 0, 1], t: [1, 2, 0]}\n  normals: [[0, 1, 0]]\n"
      "  profile: local_ba\n  s: 2000\n",
      "g.yaml");
  const std::unique_ptr<Factor> factor = createFactor(config.root());
  const Eigen::Matrix3d info = static_cast<PlanPriorFactor&>(*factor).translationInformation();
  EXPECT_NEAR(info(1, 1), 2000.0 + 50.0, 1e-9);
  EXPECT_NEAR(info(0, 0), 50.0, 1e-12);
  const Config bad = Config::fromString(
      "type: plan_prior\nkeys: [X4]\nparams:\n  target: {q: [0, 0, 0, 1], t: [1, .nan, 0]}\n", "g.yaml");
  EXPECT_THROW(createFactor(bad.root()), Error);
  const Config profile = Config::fromString(
      "type: plan_prior\nkeys: [X4]\nparams:\n  target: {q: [0, 0, 0, 1], t: [1, 2, 0]}\n  profile: tight\n", "g.yaml");
  EXPECT_THROW(createFactor(profile.root()), Error);
}

}  // namespace
}  // namespace mvp
