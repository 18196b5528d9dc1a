#include "semantics/point_labeler.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace mvp {
namespace {

const Eigen::Vector3d kPoint(3.0, 0.0, 1.5);
const Eigen::Vector3d kCamera(0.0, 0.0, 1.3);
const Eigen::Vector3d kLevelView = (kCamera - kPoint).normalized();

// Feeds `labels` ('w' wall, 'f' floor) seen level from 3 m; returns the wall decision after each.
std::string decisions(const PointLabeler& labeler, const std::string& labels) {
  PointLabelState state;
  std::string out;
  for (char c : labels) {
    labeler.observe(c == 'w' ? SemanticClass::Wall : SemanticClass::Floor, kPoint, kCamera, kLevelView, &state);
    out += labeler.isWall(state) ? 'W' : '.';
  }
  return out;
}

TEST(PointLabeler, HysteresisIgnoresIsolatedContraryLabels) {
  const PointLabeler labeler{PointLabelerParams{}};
  // Wall from the second wall label on; single (and double) floor labels do not flip it.
  EXPECT_EQ(decisions(labeler, "wwwwwfwwwffwwfw"), ".WWWWWWWWWWWWWW");
  // Sustained contrary evidence does flip it: from saturation (+5) the counter must reach -2.
  EXPECT_EQ(decisions(labeler, "wwwwwwwfffffff"), ".WWWWWWWWWWWW.");
}

// A point the SLAM fused into another: the evidence of both counts, so the kept point's single wall
// label is no longer alone and a weak contrary label of its own does not outvote the merged one's.
TEST(PointLabeler, AFusedPointKeepsTheEvidenceOfBoth) {
  const PointLabeler labeler{PointLabelerParams{}};
  const auto feed = [&](const std::string& labels) {
    PointLabelState state;
    for (char c : labels) {
      labeler.observe(c == 'w' ? SemanticClass::Wall : SemanticClass::Floor, kPoint, kCamera, kLevelView, &state);
    }
    return state;
  };
  const PointLabelState kept = feed("w"), merged = feed("wwww");
  EXPECT_FALSE(labeler.isWall(kept));  // one wall label: below the flip margin
  const PointLabelState joined = labeler.merge(kept, merged);
  EXPECT_EQ(joined.observations, 5);
  EXPECT_EQ(joined.counter, 5);
  EXPECT_TRUE(labeler.isWall(joined));
  // Saturated, and the contrary evidence subtracts.
  EXPECT_EQ(labeler.merge(feed("wwwwww"), feed("wwwwww")).counter, 5);
  EXPECT_FALSE(labeler.merge(feed("fff"), feed("w")).wall);
}

TEST(PointLabeler, WithoutHysteresisTheLastLabelWins) {
  PointLabelerParams params;
  params.hysteresis = false;
  EXPECT_EQ(decisions(PointLabeler(params), "wwwwfw"), "WWWW.W");
}

TEST(PointLabeler, WithholdingKeepsNewPointsOutUntilTheirLabelIsStable) {
  PointLabelerParams params;  // off as shipped
  params.withholding = true;
  params.withhold_observations = 6;
  EXPECT_EQ(decisions(PointLabeler(params), "wwwwwww"), ".....WW");
  params.withholding = false;
  EXPECT_EQ(decisions(PointLabeler(params), "www"), ".WW");  // the hysteresis alone: wall at counter 2
}

TEST(PointLabeler, GravityFilterDemotesWallLabelsSeenFromSteeplyAbove) {
  // A floor point next to a wall, seen from 1.3 m above at 0.6 m: labelled wall by bleed-through.
  const Eigen::Vector3d floor_point(0.6, 0.0, 0.0);
  const Eigen::Vector3d steep_view = (kCamera - floor_point).normalized();  // ~65 deg elevation
  PointLabeler labeler{PointLabelerParams{}};
  PointLabelState state;
  for (int i = 0; i < 6; ++i) labeler.observe(SemanticClass::Wall, floor_point, kCamera, steep_view, &state);
  EXPECT_FALSE(labeler.isWall(state));
  PointLabelerParams off;
  off.gravity_filter = false;
  PointLabeler unfiltered(off);
  PointLabelState raw;
  for (int i = 0; i < 6; ++i) unfiltered.observe(SemanticClass::Wall, floor_point, kCamera, steep_view, &raw);
  EXPECT_TRUE(unfiltered.isWall(raw));
}

TEST(PointLabeler, DepthBandRejectsNearAndFarProjections) {
  const PointLabeler labeler{PointLabelerParams{}};
  PointLabelState state;
  const Eigen::Vector3d far_point(12.0, 0.0, 1.3), near_point(0.3, 0.0, 1.3);
  EXPECT_FALSE(labeler.observe(SemanticClass::Wall, far_point, kCamera, -Eigen::Vector3d::UnitX(), &state));
  EXPECT_FALSE(labeler.observe(SemanticClass::Wall, near_point, kCamera, -Eigen::Vector3d::UnitX(), &state));
  EXPECT_EQ(state.observations, 0);
  EXPECT_TRUE(labeler.observe(SemanticClass::Wall, kPoint, kCamera, kLevelView, &state));
  EXPECT_FALSE(labeler.observe(SemanticClass::Unknown, kPoint, kCamera, kLevelView, &state));  // masked pixel
  PointLabelerParams off;
  off.depth_band = false;
  EXPECT_TRUE(PointLabeler(off).observe(SemanticClass::Wall, far_point, kCamera, -Eigen::Vector3d::UnitX(), &state));
}

TEST(PointLabeler, ConfigOverridesAndChecksRanges) {
  const auto params = PointLabelerParams::fromConfig(
      Config::fromString("saturation: 8\nflip_margin: 4\ngravity_filter: false\n", "walls.yaml").root());
  EXPECT_EQ(params.saturation, 8);
  EXPECT_EQ(params.flip_margin, 4);
  EXPECT_FALSE(params.gravity_filter);
  EXPECT_THROW(PointLabelerParams::fromConfig(Config::fromString("saturation: 2\nflip_margin: 3\n", "w.yaml").root()),
               Error);
}

}  // namespace
}  // namespace mvp
