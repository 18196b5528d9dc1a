#include "eval/pose_association.hpp"

#include <gtest/gtest.h>

namespace mvp::eval {
namespace {

std::vector<StampedPose> stamps(const std::vector<double>& times) {
  std::vector<StampedPose> poses;
  for (double t : times) poses.push_back({t, SE3()});
  return poses;
}

TEST(PoseAssociation, MatchesWithinTheToleranceOnly) {
  const auto reference = stamps({0.0, 1.0, 2.0, 3.0});
  const auto estimate = stamps({0.01, 1.049, 2.051, 2.95});
  const auto pairs = associateByTime(reference, estimate, 0.05);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].reference, 0u);
  EXPECT_EQ(pairs[1].reference, 1u);
  EXPECT_EQ(pairs[1].estimate, 1u);
  EXPECT_EQ(pairs[2].reference, 3u);
  EXPECT_EQ(pairs[2].estimate, 3u);
}

TEST(PoseAssociation, EachEstimateServesOneReferencePose) {
  // Both reference poses are nearest to the estimate at 1.011; the closer one (1.02) takes it and the
  // other falls back on its second candidate, 1.045, still within the tolerance.
  const auto reference = stamps({1.00, 1.02});
  const auto estimate = stamps({1.011, 1.045});
  const auto pairs = associateByTime(reference, estimate, 0.05);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].reference, 0u);
  EXPECT_EQ(pairs[0].estimate, 1u);
  EXPECT_EQ(pairs[1].reference, 1u);
  EXPECT_EQ(pairs[1].estimate, 0u);
  // A sparse estimate cannot cover a dense reference twice.
  EXPECT_EQ(associateByTime(stamps({0.0, 0.02, 0.04}), stamps({0.02}), 0.05).size(), 1u);
}

TEST(PoseAssociation, SkipsTheHead) {
  const auto reference = stamps({10.0, 12.0, 14.9999, 15.0, 16.0});
  EXPECT_EQ(firstEvaluatedPose(reference, 5.0), 3u);
  EXPECT_EQ(firstEvaluatedPose(reference, 100.0), 5u);
  const auto pairs = associateByTime(reference, reference, 0.05, 3);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].reference, 3u);
}

TEST(PoseAssociation, NoOverlapGivesNoPairs) {
  EXPECT_TRUE(associateByTime(stamps({0.0, 1.0}), stamps({5.0, 6.0}), 0.05).empty());
  EXPECT_TRUE(associateByTime(stamps({0.0}), {}, 0.05).empty());
}

}  // namespace
}  // namespace mvp::eval
