#include "semantics/wall_crossing.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

TEST(WallCrossing, AnXCrossesButCornersAndTJunctionsDoNot) {
  const WallCrossingParams params;
  const Eigen::Vector2d a0(0, 0), a1(4, 0);
  EXPECT_TRUE(segmentsCross(a0, a1, {2, -1}, {2, 1}, params));        // an X
  EXPECT_TRUE(segmentsCross(a0, a1, {1, -1}, {3, 1}, params));        // a diagonal X (45 deg)
  EXPECT_FALSE(segmentsCross(a0, a1, {2, -0.2}, {2, 2}, params));     // a T-junction, drifted 0.2 m through
  EXPECT_FALSE(segmentsCross(a0, a1, {0.2, -1}, {0.2, 1}, params));   // near a's end: a corner
  EXPECT_FALSE(segmentsCross(a0, a1, {5, -1}, {5, 1}, params));       // past a's end
  EXPECT_FALSE(segmentsCross(a0, a1, {0, 0.1}, {4, -0.2}, params));   // 4 deg apart: one wall twice
  EXPECT_TRUE(segmentsCross(a0, a1, {1, -0.5}, {3, 0.5}, params));    // 27 deg: a corner's diagonal
  EXPECT_TRUE(segmentsCross(a0, a1, {0.5, -0.45}, {3.5, 0.45}, params));  // 17 deg: still one
  EXPECT_FALSE(segmentsCross(a0, a1, {0, 1}, {4, 1}, params));        // parallel
  EXPECT_FALSE(segmentsCross(a0, a1, {2, -0.25}, {2, 0.25}, params)); // too short to lie inside by the margin
}

TEST(WallCrossing, ConfigReadsItsKeys) {
  const Config config = Config::fromString("enabled: false\nend_margin_m: 0.5\nmin_angle_deg: 30\n", "c.yaml");
  const WallCrossingParams p = WallCrossingParams::fromConfig(config.root());
  EXPECT_FALSE(p.enabled);
  EXPECT_DOUBLE_EQ(p.end_margin_m, 0.5);
  EXPECT_DOUBLE_EQ(p.min_angle_deg, 30.0);
  EXPECT_NO_THROW(config.rejectUnusedKeys());
  EXPECT_THROW(WallCrossingParams::fromConfig(Config::fromString("min_angle_deg: 120\n", "c.yaml").root()), std::exception);
}

}  // namespace
}  // namespace mvp
