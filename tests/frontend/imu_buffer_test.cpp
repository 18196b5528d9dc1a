#include "frontend/slam/imu_buffer.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mvp
