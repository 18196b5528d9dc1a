#include "factors/imu_preintegrator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"

namespace mvp {
namespace {

PreintegrationParams testParams() { return PreintegrationParams::fromNoise(test::backToBackRig().imu); }

ImuBias someBias() {
  ImuBias bias;
  bias.gyro = Eigen::Vector3d(0.002, -0.001, 0.003);
  bias.accel = Eigen::Vector3d(0.05, -0.03, 0.02);
  return bias;
}

NavState navStateAt(double t) {
  const test::BodyState s = test::bodyStateAt(t);
  NavState nav;
  nav.t = t;
  nav.R_world_imu = s.T_world_body.rotation();
  nav.p_world = s.T_world_body.translation();
  nav.v_world = s.velocity;
  return nav;
}

ImuPreintegrator integrated(double t0, double t1, const ImuBias& true_bias, const ImuBias& linearization) {
  ImuPreintegrator pre(testParams(), linearization);
  pre.integrateSamples(test::imuSamples(t0, t1, 1000.0, true_bias), t0, t1);
  return pre;
}

TEST(ImuPreintegrator, PredictsTheTrueStateFromExactSamples) {
  const ImuBias bias = someBias();
  const ImuPreintegrator pre = integrated(1.0, 1.5, bias, bias);
  const NavState predicted = pre.predict(navStateAt(1.0), bias);
  const NavState truth = navStateAt(1.5);
  EXPECT_NEAR(pre.result().dt, 0.5, 1e-12);
  EXPECT_LT(so3::log(Eigen::Matrix3d(truth.R_world_imu.transpose() * predicted.R_world_imu)).norm(), 1e-6);
  // What remains is the discretization error of the per-sample (Euler) model at 1 kHz.
  EXPECT_LT((predicted.v_world - truth.v_world).norm(), 2e-4);
  EXPECT_LT((predicted.p_world - truth.p_world).norm(), 5e-5);
}

TEST(ImuPreintegrator, IntervalEndsBetweenSamplesAreInterpolated) {
  const ImuBias bias;
  ImuPreintegrator pre(testParams(), bias);
  pre.integrateSamples(test::imuSamples(0.0, 1.0, 200.0, bias), 0.1234, 0.4567);
  EXPECT_NEAR(pre.result().dt, 0.4567 - 0.1234, 1e-12);
  const NavState predicted = pre.predict(navStateAt(0.1234), bias);
  EXPECT_LT((predicted.p_world - navStateAt(0.4567).p_world).norm(), 5e-4);  // 200 Hz discretization
}

TEST(ImuPreintegrator, BiasJacobiansMatchReintegration) {
  const ImuBias linearization;
  ImuPreintegrator pre = integrated(0.0, 0.3, linearization, linearization);
  const PreintegratedImu base = pre.result();
  const double h = 1e-5;
  for (int k = 0; k < 6; ++k) {
    ImuBias plus, minus;
    (k < 3 ? plus.gyro : plus.accel)[k % 3] = h;
    (k < 3 ? minus.gyro : minus.accel)[k % 3] = -h;
    ImuPreintegrator moved = pre;
    moved.reintegrate(plus);
    const PreintegratedImu up = moved.result();
    moved.reintegrate(minus);
    const PreintegratedImu down = moved.result();
    const Eigen::Vector3d dv = (up.dv - down.dv) / (2 * h);
    const Eigen::Vector3d dp = (up.dp - down.dp) / (2 * h);
    const Eigen::Vector3d dR = so3::log(Eigen::Matrix3d(down.dR.transpose() * up.dR)) / (2 * h);
    const Eigen::Vector3d expected_dv = k < 3 ? base.dv_dbg.col(k) : base.dv_dba.col(k - 3);
    const Eigen::Vector3d expected_dp = k < 3 ? base.dp_dbg.col(k) : base.dp_dba.col(k - 3);
    EXPECT_LT((dv - expected_dv).norm(), 1e-5 * std::max(1.0, expected_dv.norm())) << "bias " << k;
    EXPECT_LT((dp - expected_dp).norm(), 1e-5 * std::max(1.0, expected_dp.norm())) << "bias " << k;
    if (k < 3) {
      EXPECT_LT((dR - base.dR_dbg.col(k)).norm(), 1e-5) << "bias " << k;
    }
  }
}

TEST(ImuPreintegrator, FirstOrderCorrectionApproximatesReintegration) {
  const ImuBias zero;
  const ImuBias bias = someBias();
  ImuPreintegrator pre = integrated(0.0, 0.2, bias, zero);
  const Eigen::Vector3d corrected = pre.result().correctedDeltaP(bias);
  const Eigen::Vector3d uncorrected = pre.result().dp;
  pre.reintegrate(bias);
  // The correction removes almost all of the bias effect; what is left is second order.
  const double before = (uncorrected - pre.result().dp).norm();
  const double after = (corrected - pre.result().dp).norm();
  EXPECT_GT(before, 1e-4);
  EXPECT_LT(after, 1e-2 * before);
}

TEST(ImuPreintegrator, ReintegrationEqualsFreshIntegration) {
  const ImuBias bias = someBias();
  ImuPreintegrator pre = integrated(0.0, 0.2, bias, ImuBias());
  EXPECT_GT(pre.biasChange(bias), 0.04);
  pre.reintegrate(bias);
  const ImuPreintegrator fresh = integrated(0.0, 0.2, bias, bias);
  EXPECT_LT((pre.result().dp - fresh.result().dp).norm(), 1e-14);
  EXPECT_LT((pre.result().covariance - fresh.result().covariance).norm(), 1e-18);
  EXPECT_EQ(pre.biasChange(bias), 0.0);
}

// Culling a keyframe joins its two IMU links: the joined one predicts the state two intervals on, with
// the covariance of integrating the whole span at once.
TEST(ImuPreintegrator, ConcatenationEqualsIntegratingBothIntervals) {
  const ImuBias bias = someBias();
  const ImuPreintegrator first = integrated(0.0, 0.3, bias, bias);
  const ImuPreintegrator second = integrated(0.3, 0.5, bias, someBias());
  const ImuPreintegrator joined = ImuPreintegrator::concatenate(first, second);
  const ImuPreintegrator whole = integrated(0.0, 0.5, bias, bias);
  EXPECT_EQ(joined.measurementCount(), first.measurementCount() + second.measurementCount());
  EXPECT_NEAR(joined.result().dt, 0.5, 1e-9);
  EXPECT_LT((joined.result().dp - whole.result().dp).norm(), 1e-9);
  EXPECT_LT(so3::log(Eigen::Matrix3d(joined.result().dR.transpose() * whole.result().dR)).norm(), 1e-9);
  EXPECT_LT((joined.result().covariance - whole.result().covariance).norm(), 1e-6 * whole.result().covariance.norm());
  const NavState predicted = joined.predict(navStateAt(0.0), bias);
  EXPECT_LT((predicted.p_world - navStateAt(0.5).p_world).norm(), 1e-3);
}

TEST(ImuPreintegrator, CovarianceMatchesMonteCarlo) {
  // Noisy measurements through the same integrator: the sample covariance of the increments must match
  // the propagated one.
  const PreintegrationParams params = testParams();
  const double rate = 200.0, t1 = 0.2;
  const auto samples = test::imuSamples(0.0, t1, rate, ImuBias());
  ImuPreintegrator nominal(params, ImuBias());
  nominal.integrateSamples(samples, 0.0, t1);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const int runs = 400;
  std::vector<Eigen::Matrix<double, 9, 1>> errors;
  for (int run = 0; run < runs; ++run) {
    ImuPreintegrator noisy(params, ImuBias());
    for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
      const double dt = samples[k + 1].t - samples[k].t;
      const Eigen::Vector3d ng(normal(rng), normal(rng), normal(rng));
      const Eigen::Vector3d na(normal(rng), normal(rng), normal(rng));
      noisy.integrate(0.5 * (samples[k].gyro + samples[k + 1].gyro) + ng * params.gyro_noise_density / std::sqrt(dt),
                      0.5 * (samples[k].accel + samples[k + 1].accel) + na * params.accel_noise_density / std::sqrt(dt),
                      dt);
    }
    Eigen::Matrix<double, 9, 1> e;
    e << so3::log(Eigen::Matrix3d(nominal.result().dR.transpose() * noisy.result().dR)),
        noisy.result().dv - nominal.result().dv, noisy.result().dp - nominal.result().dp;
    errors.push_back(e);
  }
  Eigen::Matrix<double, 9, 9> sample = Eigen::Matrix<double, 9, 9>::Zero();
  for (const auto& e : errors) sample += e * e.transpose() / runs;
  const Eigen::Matrix<double, 9, 9>& propagated = nominal.result().covariance;
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(sample(i, i) / propagated(i, i), 1.0, 0.25) << "diagonal " << i;
  }
  EXPECT_LT((propagated - propagated.transpose()).norm(), 1e-15);
}

TEST(ImuPreintegrator, RejectsBadInput) {
  ImuPreintegrator pre(testParams(), ImuBias());
  EXPECT_THROW(pre.integrate(Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero(), 0.001), Error);
  EXPECT_THROW(pre.integrate(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0), Error);
  EXPECT_THROW(pre.integrateSamples(test::imuSamples(0.0, 0.1, 100.0, ImuBias()), 0.0, 0.2), Error);
  PreintegrationParams no_noise = testParams();
  no_noise.gyro_noise_density = 0.0;
  EXPECT_THROW(ImuPreintegrator(no_noise, ImuBias()), Error);
}

}  // namespace
}  // namespace mvp
