#include "eval/wall_geometry.hpp"

#include <gtest/gtest.h>

namespace mvp::eval {
namespace {

const Segment2 kWall{{0, 0}, {10, 0}};

TEST(WallGeometry, AngleIsUndirected) {
  EXPECT_NEAR(lineAngleDeg(kWall, {{5, 1}, {0, 1}}), 0.0, 1e-9);
  EXPECT_NEAR(lineAngleDeg(kWall, {{0, 0}, {0, 3}}), 90.0, 1e-9);
  EXPECT_NEAR(lineAngleDeg(kWall, {{0, 0}, {1, 1}}), 45.0, 1e-9);
}

TEST(WallGeometry, MeanDistanceAlongTheSegment) {
  EXPECT_NEAR(meanDistanceToLine({{2, 0.2}, {4, 0.4}}, kWall), 0.3, 1e-12);
  // Crossing the line: |d| goes 0.2 -> 0 -> 0.2 linearly, mean 0.1.
  EXPECT_NEAR(meanDistanceToLine({{2, -0.2}, {4, 0.2}}, kWall), 0.1, 1e-12);
  // The line is infinite: far beyond the end it is still 0.
  EXPECT_NEAR(meanDistanceToLine({{20, 0}, {30, 0}}, kWall), 0.0, 1e-12);
}

TEST(WallGeometry, OverlapIsClippedToTheWall) {
  EXPECT_NEAR(overlapLength({{8, 0.1}, {14, 0.1}}, kWall), 2.0, 1e-12);
  EXPECT_NEAR(overlapLength({{14, 0}, {8, 0}}, kWall), 2.0, 1e-12);
  EXPECT_NEAR(overlapLength({{-5, 0}, {-1, 0}}, kWall), 0.0, 1e-12);
  EXPECT_NEAR(overlapLength({{-5, 0}, {15, 0}}, kWall), 10.0, 1e-12);
}

TEST(WallGeometry, SignedAngleIsOfTheLinesNotTheirDirections) {
  EXPECT_NEAR(signedLineAngleDeg({{0, 0}, {1, 1}}, kWall), 45.0, 1e-9);
  EXPECT_NEAR(signedLineAngleDeg({{1, 1}, {0, 0}}, kWall), 45.0, 1e-9);  // reversed: the same line
  EXPECT_NEAR(signedLineAngleDeg({{0, 1}, {1, 0}}, kWall), -45.0, 1e-9);
  EXPECT_NEAR(signedLineAngleDeg({{0, 0}, {0, 1}}, kWall), 90.0, 1e-9);
  EXPECT_NEAR(signedLineAngleDeg({{0, 1}, {0, 0}}, kWall), 90.0, 1e-9);
}

TEST(WallGeometry, OffsetIsSignedByTheNormal) {
  EXPECT_NEAR(meanOffsetAlong({{2, 0.2}, {4, 0.4}}, kWall, {0, 1}), 0.3, 1e-12);
  EXPECT_NEAR(meanOffsetAlong({{2, 0.2}, {4, 0.4}}, kWall, {0, -1}), -0.3, 1e-12);
  EXPECT_NEAR(meanOffsetAlong({{2, -0.2}, {4, 0.2}}, kWall, {0, 1}), 0.0, 1e-12);  // crossing
  EXPECT_NEAR(meanOffsetAlong({{20, -0.1}, {30, -0.1}}, kWall, {0, 1}), -0.1, 1e-12);  // the line is infinite
}

TEST(WallGeometry, PointToSegmentDistance) {
  EXPECT_NEAR(distanceToSegment({5, 0.3}, kWall), 0.3, 1e-12);
  EXPECT_NEAR(distanceToSegment({13, 4}, kWall), 5.0, 1e-12);
  EXPECT_NEAR(distanceToSegment({-3, -4}, kWall), 5.0, 1e-12);
}

}  // namespace
}  // namespace mvp::eval
