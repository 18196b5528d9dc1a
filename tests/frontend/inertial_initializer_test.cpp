#include "frontend/inertial/inertial_initializer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/error.hpp"

#include "core/geometry/so3.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"

namespace mvp {
namespace {

constexpr double kScale = 2.5;  // metric = kScale x visual

struct Window {
  InertialInitInput input;
  Eigen::Matrix3d R_visual_world;
  std::vector<Eigen::Vector3d> true_velocities_visual;
};

// Keyframes every 0.25 s over [t0, t0 + duration] of the analytic trajectory, seen by a visual map at
// scale 1/kScale in a frame turned away from gravity; the IMU carries `bias`. `pose_noise_m` perturbs
// the visual keyframe positions (metric), as a real map's would be.
Window window(double t0, double duration, const ImuBias& bias, double pose_noise_m = 0.0) {
  Window w;
  w.R_visual_world = so3::exp(Eigen::Vector3d(0.3, -0.2, 0.7));
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, pose_noise_m);
  const PreintegrationParams params = PreintegrationParams::fromNoise(test::backToBackRig().imu);
  const int keyframes = static_cast<int>(std::lround(duration / 0.25)) + 1;
  for (int k = 0; k < keyframes; ++k) {
    const double t = t0 + 0.25 * k;
    const test::BodyState s = test::bodyStateAt(t);
    Eigen::Vector3d p = s.T_world_body.translation();
    if (pose_noise_m > 0) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    w.input.visual_poses.emplace_back(w.R_visual_world * s.T_world_body.rotation(), w.R_visual_world * p / kScale);
    w.true_velocities_visual.push_back(w.R_visual_world * s.velocity);
    if (k == 0) continue;
    auto pre = std::make_shared<ImuPreintegrator>(params, ImuBias());
    pre->integrateSamples(test::imuSamples(t - 0.25, t, 1000.0, bias), t - 0.25, t);
    w.input.preintegrations.push_back(pre);
  }
  return w;
}

ImuBias trueBias() {
  ImuBias bias;
  bias.gyro = Eigen::Vector3d(0.004, -0.003, 0.002);
  bias.accel = Eigen::Vector3d(0.06, -0.04, 0.05);
  return bias;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

TEST(InertialInitializer, RecoversScaleGravityVelocitiesAndBias) {
  const Window w = window(1.0, 3.0, trueBias());
  const InertialInitResult r = initializeInertial(w.input, InertialInitParams{});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_NEAR(r.scale / kScale, 1.0, 0.01);
  EXPECT_LT(r.log_scale_sigma, 0.1);
  EXPECT_LT(angleDeg(r.gravity_visual, w.R_visual_world * Eigen::Vector3d(0, 0, -1)), 0.5);
  EXPECT_LT((r.bias.gyro - trueBias().gyro).norm(), 5e-4);
  EXPECT_LT((r.bias.accel - trueBias().accel).norm(), 0.05);
  for (std::size_t k = 0; k < r.velocities_visual.size(); ++k) {
    EXPECT_LT((r.velocities_visual[k] - w.true_velocities_visual[k]).norm(), 0.05) << "keyframe " << k;
  }
  EXPECT_LT((r.R_world_visual * r.gravity_visual - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
}

TEST(InertialInitializer, ToleratesMillimetreNoiseInTheVisualMap) {
  // 2 mm of noise on every keyframe position (the defaults' assumption).
  const Window w = window(1.0, 3.0, trueBias(), 0.002);
  const InertialInitResult r = initializeInertial(w.input, InertialInitParams{});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_NEAR(r.scale / kScale, 1.0, 0.03);
  EXPECT_LT(angleDeg(r.gravity_visual, w.R_visual_world * Eigen::Vector3d(0, 0, -1)), 1.0);
  EXPECT_LT((r.bias.gyro - trueBias().gyro).norm(), 1e-3);
  EXPECT_LT((r.bias.accel - trueBias().accel).norm(), 0.05);
}

TEST(InertialInitializer, RefusesAWindowWithoutAcceleration) {
  // Constant velocity along a straight line, no rotation: any scale explains the IMU.
  InertialInitInput input;
  const PreintegrationParams params = PreintegrationParams::fromNoise(test::backToBackRig().imu);
  const Eigen::Vector3d v(1.0, 0.0, 0.0);
  for (int k = 0; k < 9; ++k) {
    input.visual_poses.emplace_back(Eigen::Matrix3d::Identity(), v * (0.25 * k) / kScale);
    if (k == 0) continue;
    auto pre = std::make_shared<ImuPreintegrator>(params, ImuBias());
    for (int i = 0; i < 250; ++i) pre->integrate(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), 0.001);
    input.preintegrations.push_back(pre);
  }
  const InertialInitResult r = initializeInertial(input, InertialInitParams{});
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.failure.empty());
}

// At rest with a scale prior (a seeded map): the scale cannot be observed, gravity and the gyro bias
// can, and the window is accepted with the prior's scale and the IMU's own scale sigma reported.
TEST(InertialInitializer, AcceptsARestingWindowWhenTheMapKnowsItsScale) {
  InertialInitInput input;
  const PreintegrationParams params = PreintegrationParams::fromNoise(test::backToBackRig().imu);
  const Eigen::Matrix3d R_visual_imu = so3::exp(Eigen::Vector3d(0.1, -0.05, 0.4));
  ImuBias bias;
  bias.gyro = Eigen::Vector3d(0.004, -0.003, 0.002);
  for (int k = 0; k < 9; ++k) {
    input.visual_poses.emplace_back(R_visual_imu, Eigen::Vector3d(0.5, 0.2, 0.0));
    if (k == 0) continue;
    auto pre = std::make_shared<ImuPreintegrator>(params, ImuBias());
    const Eigen::Vector3d specific_force = R_visual_imu.transpose() * Eigen::Vector3d(0, 0, 9.81);
    for (int i = 0; i < 250; ++i) pre->integrate(bias.gyro, specific_force, 0.001);
    input.preintegrations.push_back(pre);
  }
  const InertialInitResult without = initializeInertial(input, InertialInitParams{});
  EXPECT_FALSE(without.success);
  input.log_scale_prior_sigma = 0.3;
  const InertialInitResult r = initializeInertial(input, InertialInitParams{});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_NEAR(r.scale, 1.0, 0.01);
  EXPECT_FALSE(r.scale_observed);
  EXPECT_GT(r.imu_log_scale_sigma, 1.0);
  EXPECT_LE(r.log_scale_sigma, 0.3 + 1e-6);
  EXPECT_LT(angleDeg(r.gravity_visual, Eigen::Vector3d(0, 0, -1)), 0.5);
  EXPECT_LT((r.bias.gyro - bias.gyro).norm(), 5e-4);
  for (const Eigen::Vector3d& v : r.velocities_visual) EXPECT_LT(v.norm(), 0.01);
}

TEST(InertialInitializer, AScalePriorDoesNotHideWhatTheImuObserves) {
  Window w = window(1.0, 3.0, trueBias());
  w.input.log_scale_prior_sigma = 0.3;  // the prior says 1, the IMU says kScale
  const InertialInitResult r = initializeInertial(w.input, InertialInitParams{});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_TRUE(r.scale_observed);
  EXPECT_LT(r.imu_log_scale_sigma, 0.1);
  EXPECT_NEAR(r.scale / kScale, 1.0, 0.05);
}

// The map's unit is arbitrary (a seed's guess), the walk and the IMU are not: what the IMU tells of the
// scale, beside the seed's prior, must not depend on the unit. With the keyframes' sigma converted at the
// linear guess's scale, the same 2 s walk in a map 2.5 and 0.47 times metric gave an IMU sigma(log s) of
// 0.098 and 0.035.
TEST(InertialInitializer, WhatTheImuSaysOfTheScaleDoesNotDependOnTheMapUnit) {
  std::vector<double> imu_sigmas;
  for (double metric_per_unit : {kScale, 0.47}) {
    Window w = window(1.0, 2.0, trueBias(), 0.002);
    for (SE3& pose : w.input.visual_poses) pose = SE3(pose.rotation(), pose.translation() * kScale / metric_per_unit);
    w.input.log_scale_prior_sigma = 0.3;  // the seed's prior: the map is metric, give or take 30 %
    const InertialInitResult r = initializeInertial(w.input, InertialInitParams{});
    ASSERT_TRUE(r.success) << r.failure;
    imu_sigmas.push_back(r.imu_log_scale_sigma);
  }
  EXPECT_NEAR(imu_sigmas[0] / imu_sigmas[1], 1.0, 0.1);
}

// A MAP that leaves the plausible range is refused as it stands: solved again with the keyframes' sigma
// converted at that scale, tour_floor_EG's seeded start (1.6e-12) let the solver step to infinity.
TEST(InertialInitializer, RefusesAScaleOutsideThePlausibleRange) {
  Window w = window(1.0, 2.0, trueBias(), 0.002);
  w.input.log_scale_prior_sigma = 0.3;  // holds the linear guess near 1; the MAP goes to the IMU's kScale
  InertialInitParams params;
  params.max_scale = 0.8 * kScale;
  testing::internal::CaptureStderr();
  const InertialInitResult r = initializeInertial(w.input, params);
  const std::string solver_warnings = testing::internal::GetCapturedStderr();
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.failure.find("implausible scale"), std::string::npos) << r.failure;
  EXPECT_GT(r.scale, params.max_scale);
  EXPECT_TRUE(solver_warnings.empty()) << solver_warnings;
}

TEST(InertialInitializer, BadInputIsAnError) {
  Window w = window(1.0, 1.0, ImuBias());
  w.input.preintegrations.pop_back();
  EXPECT_THROW(initializeInertial(w.input, InertialInitParams{}), Error);
  InertialInitInput two;
  two.visual_poses.resize(2);
  EXPECT_THROW(initializeInertial(two, InertialInitParams{}), Error);
}

}  // namespace
}  // namespace mvp
