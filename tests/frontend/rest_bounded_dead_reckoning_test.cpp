#include "frontend/slam/rest_bounded_dead_reckoning.hpp"

#include <gtest/gtest.h>

#include "tests/frontend/rest_then_walk_imu.hpp"

namespace mvp {
namespace {

TEST(ImuBuffer, TellsRestFromAWalkAndFromATurnOnTheSpot) {
  const PreintegrationParams noise = test::hiltiImuNoise();
  const test::WalkWithRests walk;
  const ImuBuffer imu = walk.buffer(5.0, noise);
  EXPECT_TRUE(imu.atRest(0.5, 0.75, ImuBias(), noise));
  EXPECT_TRUE(imu.atRest(1.7, 1.95, ImuBias(), noise));
  EXPECT_FALSE(imu.atRest(2.1, 2.35, ImuBias(), noise));
  EXPECT_FALSE(imu.atRest(4.0, 4.25, ImuBias(), noise));  // at constant speed: the bounce
  EXPECT_FALSE(imu.atRest(5.5, 5.75, ImuBias(), noise));  // not covered

  ImuBuffer turning;  // 0.2 rad/s about the vertical, otherwise still
  for (int k = 0; k <= 1000; ++k) turning.push({k / 1000.0, Eigen::Vector3d(0, 0, 0.2), -noise.gravity});
  EXPECT_FALSE(turning.atRest(0.2, 0.45, ImuBias(), noise));
  ImuBias drifting;
  drifting.gyro = Eigen::Vector3d(0, 0, 0.2);  // the same rate is the gyro's bias: still
  EXPECT_TRUE(turning.atRest(0.2, 0.45, drifting, noise));
}

TEST(RestBoundedDeadReckoning, TakesTheVelocityErrorOutDownToTheRestAndHoldsTheRest) {
  const PreintegrationParams noise = test::hiltiImuNoise();
  const test::WalkWithRests walk;
  const ImuBuffer imu = walk.buffer(5.0, noise);
  NavState from = walk.stateAt(5.0);
  from.v_world += Eigen::Vector3d(0.1, -0.05, 0.0);  // the keyframe's velocity error
  const RestBoundedDeadReckoning bounded(imu, from, ImuBias(), noise, 0.0);
  ASSERT_TRUE(bounded.restEnd());
  EXPECT_NEAR(*bounded.restEnd(), 2.0, 0.1);
  for (const double t : {0.0, 1.0, 1.9, 2.5, 3.5, 4.5}) {
    const std::optional<SE3> pose = bounded.poseAt(t);
    ASSERT_TRUE(pose);
    const Eigen::Vector3d truth = walk.stateAt(t).p_world;
    EXPECT_LT((pose->translation() - truth).norm(), 0.03) << "t = " << t;
    const std::optional<NavState> plain = imu.propagate(from, ImuBias(), t, noise.gravity);
    if (t < 4.0) {
      EXPECT_GT((plain->p_world - truth).norm(), 0.1) << "t = " << t;  // what the bound removes
    }
  }
  EXPECT_FALSE(bounded.poseAt(5.5));
}

TEST(RestBoundedDeadReckoning, WithoutARestItIsThePlainDeadReckoning) {
  const PreintegrationParams noise = test::hiltiImuNoise();
  test::WalkWithRests walk;
  walk.first_rest_end = -1.0;  // walking from the first sample
  const ImuBuffer imu = walk.buffer(5.0, noise);
  NavState from = walk.stateAt(5.0);
  from.v_world.x() += 0.1;
  const RestBoundedDeadReckoning bounded(imu, from, ImuBias(), noise, 0.0);
  EXPECT_FALSE(bounded.restEnd());
  const std::optional<SE3> pose = bounded.poseAt(1.0);
  const std::optional<NavState> plain = imu.propagate(from, ImuBias(), 1.0, noise.gravity);
  ASSERT_TRUE(pose && plain);
  EXPECT_EQ(pose->translation(), plain->p_world);
}

// A pause in the walk before the map: the frames before it are dead-reckoned again from the pause at
// zero velocity, bounded by the rest the walk began from, not held at the pause.
TEST(RestBoundedDeadReckoning, GoesBackThroughAPauseToTheRestTheWalkBeganFrom) {
  const PreintegrationParams noise = test::hiltiImuNoise();
  test::WalkWithRests walk;
  walk.pauses = {{5.0, 6.0}};  // rest until 2 s, walk, stop at 5 s for a second, walk on
  const ImuBuffer imu = walk.buffer(9.0, noise);
  NavState from = walk.stateAt(8.5);
  from.v_world += Eigen::Vector3d(0.1, -0.05, 0.0);
  const RestBoundedDeadReckoning bounded(imu, from, ImuBias(), noise, 0.0);
  ASSERT_TRUE(bounded.restEnd() && bounded.restStart());
  EXPECT_NEAR(*bounded.restEnd(), 6.0, 0.1);
  EXPECT_NEAR(*bounded.restStart(), 5.0, 0.1);
  for (const double t : {0.5, 1.5, 3.0, 4.5, 5.5, 7.0, 8.0}) {
    const std::optional<SE3> pose = bounded.poseAt(t);
    ASSERT_TRUE(pose);
    EXPECT_LT((pose->translation() - walk.stateAt(t).p_world).norm(), 0.05) << "t = " << t;
  }
}

}  // namespace
}  // namespace mvp
