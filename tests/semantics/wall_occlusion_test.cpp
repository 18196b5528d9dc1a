#include "semantics/wall_occlusion.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

// The wall y = 2 from x = 0 to 4, 0-3 m high, facing the camera at the origin.
FittedWall wallAhead() {
  FittedWall wall;
  wall.plane = VerticalPlane::throughPoint({0, -1, 0}, {0, 2, 0});
  wall.p0 = {0, 2};
  wall.p1 = {4, 2};
  wall.z_min = 0.0;
  wall.z_max = 3.0;
  wall.inliers.resize(20);
  return wall;
}

std::vector<SightLine> linesTo(const std::vector<Eigen::Vector3d>& points) {
  std::vector<SightLine> lines;
  for (const Eigen::Vector3d& p : points) lines.push_back({Eigen::Vector3d(2, 0, 1.3), p});
  return lines;
}

TEST(WallOcclusion, PointsOnOrBeforeTheWallDoNotSeeThrough) {
  const WallOcclusionParams params;
  // On the wall, in front of it, just behind it (within the margin), and behind it but beside its ends.
  const auto lines = linesTo({{1, 2, 1}, {3, 1.5, 2}, {2, 2.2, 1}, {8, 4, 1}, {-3, 4, 1}});
  EXPECT_EQ(seeThroughCount(wallAhead(), lines, params), 0u);
  EXPECT_FALSE(isSeenThrough(wallAhead(), lines, params));
}

TEST(WallOcclusion, PointsBehindTheWallSeeThroughIt) {
  WallOcclusionParams params;
  std::vector<Eigen::Vector3d> behind;
  for (int i = 0; i < 6; ++i) behind.push_back({0.5 + 0.5 * i, 4.0, 1.0});
  behind.push_back({2, 4, 6.0});  // above the wall's top where it would cross: over it
  const auto lines = linesTo(behind);
  EXPECT_EQ(seeThroughCount(wallAhead(), lines, params), 6u);
  EXPECT_TRUE(isSeenThrough(wallAhead(), lines, params));  // 6 >= max(5, 0.25 * 20)
  params.min_see_through = 7;
  EXPECT_FALSE(isSeenThrough(wallAhead(), lines, params));
  params.enabled = false;
  params.min_see_through = 0;
  EXPECT_FALSE(isSeenThrough(wallAhead(), lines, params));
}

}  // namespace
}  // namespace mvp
