#include "core/pipeline/plan_correction_deltas.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

SE3 shifted(double x) { return SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 0.0, 0.0)); }

TEST(PlanCorrectionDeltas, KeyframesFollowTheLatestListedOneBeforeThem) {
  PlanCorrectionMessage correction;
  correction.keyframes.push_back({4, shifted(0.0), shifted(1.0)});   // moved by +1
  correction.keyframes.push_back({6, shifted(5.0), shifted(7.0)});   // moved by +2
  const std::map<std::uint64_t, SE3> deltas = keyframeDeltas(correction, {2, 3, 4, 5, 6, 9});
  EXPECT_FALSE(deltas.count(2));  // older than every listed keyframe: not moved
  EXPECT_FALSE(deltas.count(3));
  EXPECT_NEAR(deltas.at(4).translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(deltas.at(5).translation().x(), 1.0, 1e-12);  // unlisted: follows keyframe 4
  EXPECT_NEAR(deltas.at(6).translation().x(), 2.0, 1e-12);
  EXPECT_NEAR(deltas.at(9).translation().x(), 2.0, 1e-12);  // newer than the last listed
}

TEST(PlanCorrectionDeltas, AnEmptyCorrectionMovesNothing) {
  EXPECT_TRUE(keyframeDeltas(PlanCorrectionMessage{}, {1, 2, 3}).empty());
}

}  // namespace
}  // namespace mvp
