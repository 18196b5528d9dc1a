#include "floorplan/heading_alignment.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mvp {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector2d unit(double azimuth_rad) { return {std::cos(azimuth_rad), std::sin(azimuth_rad)}; }

WallFace face(double azimuth_rad, double length_m) {
  WallFace f;
  f.normal = unit(azimuth_rad);
  f.p0 = Eigen::Vector2d::Zero();
  f.p1 = length_m * Eigen::Vector2d(-f.normal.y(), f.normal.x());
  return f;
}

// A rectangular building (faces facing all four ways) with one wing drawn 30 deg off the axes.
std::vector<WallFace> building() {
  std::vector<WallFace> faces;
  for (int k = 0; k < 4; ++k) faces.push_back(face(k * M_PI / 2.0, 10.0));
  faces.push_back(face(30.0 * kDeg, 3.0));
  return faces;
}

HeadingAlignmentParams params(double max_deg) {
  HeadingAlignmentParams p;
  p.max_offset_rad = max_deg * kDeg;
  return p;
}

TEST(HeadingAlignment, RecoversTheYawErrorCommonToTheWallsDespiteTheirOwnFitErrors) {
  // Walls seen with the map turned by -4 deg, each fit off by up to 0.8 deg more, facing three ways.
  const double error = -4.0 * kDeg;
  const std::vector<WallDirection> walls = {{unit(error + 0.6 * kDeg), 3.0}, {unit(M_PI / 2 + error - 0.8 * kDeg), 2.0},
                                            {unit(M_PI + error + 0.2 * kDeg), 4.0}, {unit(-M_PI / 2 + error), 1.5}};
  const std::optional<HeadingAlignment> a = alignHeading(building(), walls, params(15.0));
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->offset_rad, 4.0 * kDeg, 0.5 * kDeg);
  EXPECT_DOUBLE_EQ(a->agreement, 1.0);
  EXPECT_DOUBLE_EQ(a->wall_length_m, 10.5);
}

TEST(HeadingAlignment, OppositeFacesDoNotMixAndTheTurnStaysWithinTheSearchedRange) {
  // A wall facing +x turned 12 deg: within a 15 deg search it is brought back; within 10 deg the nearest
  // direction (the 30 deg wing is 18 deg away, the -x faces 168 deg) is out of reach.
  const std::vector<WallDirection> walls = {{unit(12.0 * kDeg), 7.0}};
  const std::optional<HeadingAlignment> wide = alignHeading(building(), walls, params(15.0));
  ASSERT_TRUE(wide);
  EXPECT_NEAR(wide->offset_rad, -12.0 * kDeg, 0.2 * kDeg);
  EXPECT_FALSE(alignHeading(building(), walls, params(10.0)));
}

TEST(HeadingAlignment, NeedsEnoughWallLengthAndMostOfItAgreeing) {
  const std::vector<WallDirection> short_walls = {{unit(2.0 * kDeg), 2.0}, {unit(M_PI + 2.0 * kDeg), 2.0}};
  EXPECT_FALSE(alignHeading(building(), short_walls, params(15.0)));  // 4 m < 6 m
  // Two walls agree on -2 deg, a longer third (a diagonal the plan does not have) agrees with nothing.
  const std::vector<WallDirection> mixed = {{unit(2.0 * kDeg), 2.0}, {unit(M_PI + 2.0 * kDeg), 2.0}, {unit(60.0 * kDeg), 5.0}};
  EXPECT_FALSE(alignHeading(building(), mixed, params(15.0)));
  EXPECT_FALSE(alignHeading({}, mixed, params(15.0)));
}

TEST(HeadingAlignment, AnAlignedMapIsLeftAlone) {
  const std::vector<WallDirection> walls = {{unit(0.0), 4.0}, {unit(M_PI / 2), 4.0}};
  const std::optional<HeadingAlignment> a = alignHeading(building(), walls, params(15.0));
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->offset_rad, 0.0, 0.1 * kDeg);
}

}  // namespace
}  // namespace mvp
