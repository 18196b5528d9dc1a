#include "floorplan/wall_face.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace mvp {
namespace {

TEST(WallFace, DistancesAndGeometry) {
  WallFace f;
  f.p0 = {0, 0}, f.p1 = {2, 0}, f.normal = {0, 1};
  EXPECT_DOUBLE_EQ(f.length(), 2.0);
  EXPECT_DOUBLE_EQ(f.signedDistance({1, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(f.signedDistance({1, -0.5}), -0.5);
  EXPECT_DOUBLE_EQ(f.distanceToSegment({3, 0}), 1.0);
  EXPECT_DOUBLE_EQ(f.distanceToSegment({1, -2}), 2.0);
  EXPECT_DOUBLE_EQ(totalLength({f, f}), 4.0);
}

TEST(WallFace, ClassNamesRoundTripAndRejectOthers) {
  for (auto c : {WallClass::Exterior, WallClass::Interior, WallClass::Column}) {
    EXPECT_EQ(wallClassFromString(toString(c), "test"), c);
  }
  EXPECT_THROW(wallClassFromString("window", "test"), Error);
}

}  // namespace
}  // namespace mvp
