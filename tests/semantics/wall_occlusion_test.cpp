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

TEST(WallOcclusion, TalliesWhereLinesPassThroughAWallAndWhereTheyEndOnIt) {
  const WallOcclusionParams params;  // ending band 0.1 m
  const FittedWall wall = wallAhead();
  // Two on the wall (one 5 cm off it), one beside its extent, one in front, two through it.
  const auto lines = linesTo({{1, 2, 1}, {3, 2.05, 2}, {6, 2, 1}, {3, 1.5, 2}, {1, 4, 1}, {2.5, 5, 1.5}});
  const SightLineTally tally = tallySightLines(wall.plane, wall.p0, wall.p1, wall.z_min, wall.z_max, lines, params);
  ASSERT_EQ(tally.ending.size(), 2u);
  ASSERT_EQ(tally.through.size(), 2u);
  EXPECT_NEAR(tally.through[0].x(), 1.5, 1e-9);  // (2, 0) to (1, 4) crosses y = 2 at x = 1.5
  EXPECT_NEAR(tally.through[0].y(), 2.0, 1e-9);
}

// A tally on the wall y = 2 (x 0..4): lines through it at x in [through_from, through_to), ending on it
// elsewhere, every 5 cm.
SightLineTally tallyAlong(double through_from, double through_to) {
  SightLineTally tally;
  for (double x = 0.025; x < 4.0; x += 0.05) {
    if (x >= through_from && x < through_to) tally.through.push_back({x, 2.0});
    else tally.ending.push_back({x, 2.0});
  }
  return tally;
}

TEST(WallOcclusion, AWallIsRejectedWhenLinesPassThroughMostOfItNotThroughADoor) {
  WallOcclusionParams params;  // 0.25 m stretches; open >= 1 m and > 50 % of the stretches with evidence
  const FittedWall wall = wallAhead();
  const auto rejected = [&](const SightLineTally& tally) {
    return isSeenThroughOverKeyframes(wall.plane, wall.p0, wall.p1, tally, params);
  };
  EXPECT_FALSE(rejected(tallyAlong(1.5, 2.4)));  // a 0.9 m door
  EXPECT_FALSE(rejected(tallyAlong(0.0, 1.75)));  // open along 44 %
  EXPECT_TRUE(rejected(tallyAlong(0.0, 2.75)));   // along 69 %: open space with a post
  SightLineTally few = tallyAlong(0.0, 4.0);
  few.through.resize(9);  // fewer than 10 lines through never reject
  EXPECT_FALSE(rejected(few));
  params.max_through_fraction = 0.2;  // counting lines instead: the door's 18 of 80 reject the wall
  EXPECT_TRUE(rejected(tallyAlong(1.5, 2.4)));
  params.max_through_fraction = 1.0;
  params.across_keyframes = false;
  EXPECT_FALSE(rejected(tallyAlong(0.0, 4.0)));
  params.across_keyframes = true;
  params.enabled = false;
  EXPECT_FALSE(rejected(tallyAlong(0.0, 4.0)));
}

TEST(WallOcclusion, StretchesReadFromP0AndShowTheDoor) {
  const WallOcclusionParams params;
  const FittedWall wall = wallAhead();
  const SightLineTally tally = tallyAlong(1.5, 2.5);
  EXPECT_EQ(stretchesOf(wall.plane, wall.p0, wall.p1, tally, params), "ssssss" "oooo" "ssssss" ".");
  EXPECT_EQ(stretchesOf(wall.plane, wall.p1, wall.p0, tally, params), "." "ssssss" "oooo" "ssssss");
  EXPECT_EQ(stretchesOf(wall.plane, wall.p0, wall.p1, SightLineTally{}, params), std::string(17, '.'));
}

TEST(WallOcclusion, ADoorwayNeedsOpenStretchesBetweenTwoSolidPieces) {
  WallOcclusionParams params;  // >= 0.75 m without solid stretches, 2 of them open, pieces >= 1 m
  const auto door = doorwayIn("ssss" "s.oo" "ssss" "ss", 3.5, params);
  ASSERT_TRUE(door.has_value());
  EXPECT_DOUBLE_EQ(door->from_m, 1.25);
  EXPECT_DOUBLE_EQ(door->to_m, 2.0);
  EXPECT_EQ(door->begin, 5u);
  EXPECT_EQ(door->end, 8u);
  EXPECT_FALSE(doorwayIn("sssss" "oo" "sssss", 3.0, params));       // 0.5 m: no door the tracker keeps apart
  EXPECT_TRUE(doorwayIn("sssss" "o..o" "sssss", 3.5, params));      // two open of four
  EXPECT_FALSE(doorwayIn("sssss" "...o" "sssss", 3.5, params));     // one open stretch: no evidence
  EXPECT_FALSE(doorwayIn("sss" "oooo" "sssssss", 3.5, params));     // a 0.75 m piece before it
  EXPECT_FALSE(doorwayIn("...." "oooo" "ssssss", 3.5, params));     // nothing solid before it
  // The longest of two.
  const auto longest = doorwayIn("ssss" "ooo" "ssss" "ooooo" "ssss", 5.0, params);
  ASSERT_TRUE(longest.has_value());
  EXPECT_DOUBLE_EQ(longest->from_m, 2.75);
  params.split_at_doors = false;
  EXPECT_FALSE(doorwayIn("ssss" "s.oo" "ssss" "ss", 3.5, params));
}

TEST(WallOcclusion, AWallThatEndsInOpenSpaceIsTrimmedThere) {
  WallOcclusionParams params;
  params.trim_open_ends = true;  // >= 0.5 m without solid stretches at an end, 2 of them open, >= 1 m left
  const auto [p0_cut, p1_cut] = openEnds("o.o" "sssssss" "oo", 2.9, params);
  EXPECT_DOUBLE_EQ(p0_cut, 0.75);
  EXPECT_NEAR(p1_cut, 0.4, 1e-12);  // the last stretch is the 0.15 m left of 2.9 m
  EXPECT_EQ(openEnds("sssssss" "o.", 2.25, params), std::make_pair(0.0, 0.0));    // one open stretch: no evidence
  EXPECT_EQ(openEnds("ssssss" "..oo", 2.5, params).second, 1.0);                  // stretches without evidence go with the run
  EXPECT_EQ(openEnds("oooo" "ss", 1.5, params), std::make_pair(0.0, 0.0));       // 0.5 m would be left
  // Both ends would leave too little: the longer run alone, when that leaves enough.
  const auto longer = openEnds("oooo" "sss" "oo", 2.25, params);
  EXPECT_DOUBLE_EQ(longer.first, 1.0);
  EXPECT_DOUBLE_EQ(longer.second, 0.0);
  // trim_min_open 0: an end run without solid stretches goes whether lines passed through it or not.
  params.trim_min_open = 0;
  EXPECT_EQ(openEnds("...." "ssssss", 2.5, params), std::make_pair(1.0, 0.0));
  EXPECT_EQ(openEnds("sssssss" "..", 2.25, params), std::make_pair(0.0, 0.5));
  EXPECT_EQ(openEnds("." "sssssss", 2.0, params), std::make_pair(0.0, 0.0));  // 0.25 m: shorter than trim_min_m
  params.trim_open_ends = false;
  EXPECT_EQ(openEnds("o.o" "sssssss" "oo", 2.9, params), std::make_pair(0.0, 0.0));
}

}  // namespace
}  // namespace mvp
