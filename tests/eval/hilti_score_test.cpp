#include "eval/hilti_score.hpp"

#include <gtest/gtest.h>

namespace mvp::eval {
namespace {

TEST(HiltiScore, ZeroErrorScores100AndTenMetresScoresAboutOne) {
  EXPECT_DOUBLE_EQ(poseScore(0.0), 100.0);
  EXPECT_NEAR(poseScore(10.0), 1.0, 1e-4);  // 100 exp(-4.6052) = 0.99999...
  EXPECT_NEAR(poseScore(1.0), 63.0957, 1e-3);
}

TEST(HiltiScore, IsCappedAt100) { EXPECT_DOUBLE_EQ(poseScore(-1.0), 100.0); }

TEST(HiltiScore, RunScoreIsTheMeanOfPoseScores) {
  EXPECT_NEAR(runScore({0.0, 10.0}, 1.0), 50.5, 1e-4);
}

TEST(HiltiScore, CoverageBelow99PercentScoresZero) {
  EXPECT_DOUBLE_EQ(runScore({0.0, 0.0}, 0.9899), 0.0);
  EXPECT_DOUBLE_EQ(runScore({0.0, 0.0}, 0.99), 100.0);
  EXPECT_DOUBLE_EQ(runScore({}, 1.0), 0.0);
}

}  // namespace
}  // namespace mvp::eval
