#include "floorplan/drift_tracker.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

TEST(DriftTracker, LengthCountsFromTheInitialPoseAndResetsOnParallelExteriorMatches) {
  DriftTracker t(0.9, 0.0);
  t.addTravel(12.0);
  EXPECT_DOUBLE_EQ(t.lengthSince({1, 0}), 12.0);
  t.acceptExterior({1, 0});
  t.addTravel(5.0);
  EXPECT_DOUBLE_EQ(t.lengthSince({1, 0}), 5.0);
  EXPECT_DOUBLE_EQ(t.lengthSince({-1, 0.1}), 5.0);   // |n.n| >= 0.9: parallel, either facing
  EXPECT_DOUBLE_EQ(t.lengthSince({0, 1}), 17.0);     // perpendicular walls keep their drift
  t.acceptExterior({0.8, 0.6});                       // |dot| 0.8 with x: a new direction
  t.addTravel(1.0);
  EXPECT_DOUBLE_EQ(t.lengthSince({0.8, 0.6}), 1.0);
  EXPECT_DOUBLE_EQ(t.lengthSince({1, 0}), 6.0);
  t.addTravel(-3.0);  // negative travel is ignored
  EXPECT_DOUBLE_EQ(t.odometer(), 18.0);
}

TEST(DriftTracker, InitialLengthOffsetsTheStart) {
  DriftTracker t(0.9, 15.0);
  t.addTravel(1.0);
  EXPECT_DOUBLE_EQ(t.lengthSince({0, 1}), 16.0);
}

}  // namespace
}  // namespace mvp
