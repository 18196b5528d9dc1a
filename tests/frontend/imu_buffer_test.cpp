#include "frontend/slam/imu_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"

namespace mvp {
namespace {

ImuBuffer bufferOver(double t0, double t1) {
  ImuBuffer buffer;
  for (const ImuSample& s : test::imuSamples(t0, t1, 1000.0, ImuBias())) buffer.push(s);
  return buffer;
}

TEST(ImuBuffer, PropagatesForwardsAndBackwardsBetweenSamples) {
  const ImuBuffer buffer = bufferOver(0.0, 4.0);
  const Eigen::Vector3d gravity(0, 0, -9.81);
  for (const auto& [from, to] : {std::pair{1.0005, 2.3333}, std::pair{3.2, 1.7}}) {
    const std::optional<NavState> state = buffer.propagate(test::navStateAt(from), ImuBias(), to, gravity);
    ASSERT_TRUE(state);
    EXPECT_NEAR(state->t, to, 1e-12);
    EXPECT_LT((state->p_world - test::navStateAt(to).p_world).norm(), 1e-4) << from << " -> " << to;
    EXPECT_LT((state->v_world - test::navStateAt(to).v_world).norm(), 1e-4) << from << " -> " << to;
  }
  EXPECT_FALSE(buffer.propagate(test::navStateAt(3.0), ImuBias(), 4.5, gravity));
}

TEST(ImuBuffer, PreintegratesWhatItCoversAndIgnoresOutOfOrderSamples) {
  ImuBuffer buffer = bufferOver(0.0, 1.0);
  buffer.push({0.5, Eigen::Vector3d::Constant(100.0), Eigen::Vector3d::Constant(100.0)});  // older: ignored
  EXPECT_TRUE(buffer.covers(0.1, 0.9));
  EXPECT_FALSE(buffer.covers(0.1, 1.1));
  PreintegrationParams params;
  params.gyro_noise_density = 1e-4;
  params.accel_noise_density = 1e-3;
  const auto pre = buffer.preintegrate(0.25, 0.75, ImuBias(), params);
  const NavState predicted = pre->predict(test::navStateAt(0.25), ImuBias());
  EXPECT_LT((predicted.p_world - test::navStateAt(0.75).p_world).norm(), 1e-4);
  EXPECT_THROW(buffer.preintegrate(0.5, 1.5, ImuBias(), params), Error);
  Eigen::Vector3d accel, gyro;
  EXPECT_TRUE(buffer.mean(0.0, 0.1, &accel, &gyro));
  EXPECT_FALSE(buffer.mean(2.0, 3.0, &accel, &gyro));
}

// Walking shakes the accelerometer's magnitude; standing and turning in place leave it at gravity.
TEST(ImuBuffer, SpreadOfTheSpecificForceSeparatesShakingFromStillness) {
  ImuBuffer buffer;
  const Eigen::Vector3d gravity_up(0.0, 0.0, 9.81);
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 1e-3;
    // Still for 0.5 s (turning about the vertical: the rate does not touch the force), then a 2 Hz
    // bounce of 0.8 m/s^2 amplitude along the vertical.
    const double bounce = t < 0.5 ? 0.0 : 0.8 * std::sin(2.0 * M_PI * 2.0 * (t - 0.5));
    buffer.push({t, Eigen::Vector3d(0.0, 0.0, 0.9), gravity_up + Eigen::Vector3d(0.0, 0.0, bounce)});
  }
  const std::optional<double> still = buffer.specificForceSpread(0.0, 0.49);
  const std::optional<double> shaking = buffer.specificForceSpread(0.5, 1.0);
  ASSERT_TRUE(still && shaking);
  EXPECT_LT(*still, 1e-9);
  EXPECT_NEAR(*shaking, 0.8 / std::sqrt(2.0), 0.01);  // a sine's standard deviation over whole periods
  EXPECT_FALSE(buffer.specificForceSpread(2.0, 3.0));
}

}  // namespace
}  // namespace mvp
