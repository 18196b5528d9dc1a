#include "factors/imu_preintegration_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "core/geometry/pose4dof.hpp"
#include "factors/reference/imu_preintegration_autodiff.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

const std::vector<Key> kKeys = {X(0), V(0), B(0), X(1), V(1)};

ImuBias trueBias() {
  ImuBias bias;
  bias.gyro = Eigen::Vector3d(0.002, -0.001, 0.003);
  bias.accel = Eigen::Vector3d(0.05, -0.03, 0.02);
  return bias;
}

std::shared_ptr<ImuPreintegrator> preintegrated(double t0, double t1, const ImuBias& linearization) {
  auto pre = std::make_shared<ImuPreintegrator>(PreintegrationParams::fromNoise(test::backToBackRig().imu),
                                                linearization);
  pre->integrateSamples(test::imuSamples(t0, t1, 1000.0, trueBias()), t0, t1);
  return pre;
}

Values trueValues(double t0, double t1) {
  Values values;
  const test::BodyState a = test::bodyStateAt(t0), b = test::bodyStateAt(t1);
  values.insertPose(X(0), a.T_world_body);
  values.insertVelocity(V(0), a.velocity);
  values.insertBias(B(0), trueBias());
  values.insertPose(X(1), b.T_world_body);
  values.insertVelocity(V(1), b.velocity);
  return values;
}

// Zero up to the discretization error of 1 kHz integration, about a tenth of one sigma.
constexpr double kIntegrationResidual = 0.2;

TEST(ImuPreintegrationFactor, ResidualIsZeroAtGroundTruth) {
  const ImuPreintegrationFactor factor(kKeys, preintegrated(2.0, 2.1, trueBias()));
  EXPECT_LT(test::evaluateFactor(factor, trueValues(2.0, 2.1)).norm(), kIntegrationResidual);
}

TEST(ImuPreintegrationFactor, BiasCorrectionKeepsResidualSmall) {
  // Linearized at zero bias: the first-order correction at the true bias explains the measurements.
  const ImuPreintegrationFactor factor(kKeys, preintegrated(2.0, 2.1, ImuBias()));
  EXPECT_LT(test::evaluateFactor(factor, trueValues(2.0, 2.1)).norm(), kIntegrationResidual);
}

Values perturbed(Values values) {
  values.setPose(X(0), values.pose(X(0)) * SE3::exp((Vector6d() << 0.02, -0.01, 0.03, 0.05, 0.02, -0.04).finished()));
  values.setPose(X(1), values.pose(X(1)) * SE3::exp((Vector6d() << -0.03, 0.02, 0.01, -0.02, 0.06, 0.01).finished()));
  values.setVelocity(V(0), values.velocity(V(0)) + Eigen::Vector3d(0.1, -0.05, 0.02));
  ImuBias bias = values.bias(B(0));
  bias.gyro += Eigen::Vector3d(0.001, 0.002, -0.001);
  bias.accel += Eigen::Vector3d(-0.02, 0.01, 0.03);
  values.setBias(B(0), bias);
  return values;
}

TEST(ImuPreintegrationFactor, AnalyticJacobiansMatchNumericThroughTheManifolds) {
  const ImuPreintegrationFactor factor(kKeys, preintegrated(2.0, 2.1, ImuBias()));
  const Values values = perturbed(trueValues(2.0, 2.1));
  EXPECT_GT(test::evaluateFactor(factor, values).norm(), 1.0);
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-5);
  Values four_dof;
  for (const Key& key : values.keys()) {
    const bool pose = key.symbol() == 'X';
    if (pose) four_dof.insertPose(key, values.pose(key), true);
    else four_dof.insert(key, values.type(key), values.data(key));
  }
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, four_dof, 1e-5);
}

TEST(ImuPreintegrationFactor, MatchesItsAutodiffReference) {
  const auto pre = preintegrated(2.0, 2.1, ImuBias());
  const ImuPreintegrationFactor factor(kKeys, pre);
  const Values values = perturbed(trueValues(2.0, 2.1));
  const std::unique_ptr<ceres::CostFunction> analytic = factor.costFunction();
  const std::unique_ptr<ceres::CostFunction> autodiff(reference::ImuPreintegrationAutodiff::Create(pre->result()));
  std::vector<const double*> blocks;
  for (const Key& key : kKeys) blocks.push_back(values.data(key));
  const int sizes[5] = {7, 3, 6, 7, 3};
  std::vector<std::vector<double>> Ja(5), Jb(5);
  std::vector<double*> pa, pb;
  for (int k = 0; k < 5; ++k) {
    Ja[k].resize(9 * sizes[k]);
    Jb[k].resize(9 * sizes[k]);
    pa.push_back(Ja[k].data());
    pb.push_back(Jb[k].data());
  }
  double ra[9], rb[9];
  ASSERT_TRUE(analytic->Evaluate(blocks.data(), ra, pa.data()));
  ASSERT_TRUE(autodiff->Evaluate(blocks.data(), rb, pb.data()));
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(ra[i], rb[i], 1e-9 * std::max(1.0, std::abs(rb[i])));
  // Velocity and bias blocks are Euclidean: their ambient Jacobians agree entry by entry.
  for (int k : {1, 2, 4}) {
    for (std::size_t e = 0; e < Ja[k].size(); ++e) EXPECT_NEAR(Ja[k][e], Jb[k][e], 1e-6 * std::max(1.0, std::abs(Jb[k][e])));
  }
}

TEST(ImuPreintegrationFactor, ResidualIsInvariantToA4DofCorrection) {
  // The plan integration turns and shifts poses (and turns velocities); the increments then still hold.
  const ImuPreintegrationFactor factor(kKeys, preintegrated(2.0, 2.1, trueBias()));
  const Values values = perturbed(trueValues(2.0, 2.1));
  const Eigen::VectorXd before = test::evaluateFactor(factor, values);
  Values corrected = values;
  const Pose4Dof correction{0.4, Eigen::Vector3d(1.0, -2.0, 0.3)};
  for (Key x : {X(0), X(1)}) corrected.setPose(x, applyCorrection(correction, values.pose(x)));
  for (Key v : {V(0), V(1)}) corrected.setVelocity(v, rotationFromYaw(correction.yaw) * values.velocity(v));
  EXPECT_LT((test::evaluateFactor(factor, corrected) - before).norm(), 1e-8 * before.norm());
}

TEST(ImuPreintegrationFactor, ReintegratesOnlyForLargeBiasChanges) {
  ImuPreintegrationFactor factor(kKeys, preintegrated(2.0, 2.1, ImuBias()));
  ImuBias small;
  small.gyro.x() = 1e-4;
  EXPECT_FALSE(factor.reintegrateIfNeeded(small, 1e-3));
  EXPECT_TRUE(factor.reintegrateIfNeeded(trueBias(), 1e-3));
  EXPECT_EQ(factor.preintegrator().biasChange(trueBias()), 0.0);
  EXPECT_LT(test::evaluateFactor(factor, trueValues(2.0, 2.1)).norm(), kIntegrationResidual);
}

TEST(ImuPreintegrationFactor, CreatedByNameFromYaml) {
  std::string samples;
  for (const ImuSample& s : test::imuSamples(0.0, 0.05, 1000.0, ImuBias())) {
    samples += "[" + std::to_string(s.t) + "," + std::to_string(s.gyro.x()) + "," + std::to_string(s.gyro.y()) +
               "," + std::to_string(s.gyro.z()) + "," + std::to_string(s.accel.x()) + "," +
               std::to_string(s.accel.y()) + "," + std::to_string(s.accel.z()) + "],";
  }
  samples.pop_back();
  const Config config = Config::fromString(
      "type: imu_preintegration\nkeys: [X0, V0, B0, X1, V1]\nparams:\n  noise: {gyro_noise_density: 0.001, "
      "accel_noise_density: 0.01}\n  samples: [" + samples + "]\n",
      "imu.yaml");
  const std::unique_ptr<Factor> factor = createFactor(config.root());
  EXPECT_EQ(factor->type(), "imu_preintegration");
  EXPECT_EQ(factor->keys()[2], B(0));
  EXPECT_NEAR(static_cast<ImuPreintegrationFactor&>(*factor).preintegrator().result().dt, 0.05, 1e-9);
}

TEST(ImuPreintegrationFactor, NanSampleIsAnError) {
  const Config config = Config::fromString(
      "type: imu_preintegration\nkeys: [X0, V0, B0, X1, V1]\nparams:\n  noise: {gyro_noise_density: 0.001, "
      "accel_noise_density: 0.01}\n  samples: [[0, 0, 0, .nan, 0, 0, 9.81], [0.01, 0, 0, 0, 0, 0, 9.81]]\n",
      "imu.yaml");
  try {
    createFactor(config.root());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvp
