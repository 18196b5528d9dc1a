#include "floorplan/canonicalize.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

WallFace face(WallClass c, Eigen::Vector2d p0, Eigen::Vector2d p1, Eigen::Vector2d n) {
  WallFace f;
  f.wall_class = c, f.p0 = p0, f.p1 = p1, f.normal = n;
  return f;
}

TEST(Canonicalize, MergesCollinearSpansAndDuplicatesExteriorWins) {
  std::vector<WallFace> in{face(WallClass::Interior, {0, 0}, {2, 0}, {0, 1}),
                           face(WallClass::Exterior, {2.02, 0.01}, {5, 0.01}, {0, 1}),  // gap 2 cm, 1 cm off
                           face(WallClass::Interior, {1, 0}, {1.5, 0}, {0, 1}),         // duplicate span
                           face(WallClass::Interior, {5, 0.2}, {0, 0.2}, {0, 1})};      // parallel, 20 cm away
  const auto out = canonicalizeFaces(in);
  ASSERT_EQ(out.size(), 2u);
  const WallFace& merged = out[0].p0.y() < 0.1 ? out[0] : out[1];
  EXPECT_NEAR(merged.length(), 5.0, 0.01);
  EXPECT_EQ(merged.wall_class, WallClass::Exterior);
  EXPECT_EQ(out[0].id, 0);
  EXPECT_EQ(out[1].id, 1);
}

TEST(Canonicalize, KeepsOppositeFacesAndDropsShortOnes) {
  std::vector<WallFace> in{face(WallClass::Interior, {0, 0}, {3, 0}, {0, 1}),
                           face(WallClass::Interior, {0, 0}, {3, 0}, {0, -1}),
                           face(WallClass::Interior, {10, 0}, {10.2, 0}, {0, 1})};
  const auto out = canonicalizeFaces(in);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].normal.dot(out[1].normal), -1.0, 1e-12);
}

TEST(Canonicalize, OrientsEveryFaceTheSameWay) {
  const auto out = canonicalizeFaces({face(WallClass::Interior, {3, 0}, {0, 0}, {0, 1}),
                                      face(WallClass::Interior, {0, 1}, {3, 1}, {0, 1})});
  ASSERT_EQ(out.size(), 2u);
  for (const auto& f : out) {
    const Eigen::Vector2d d = f.p1 - f.p0;
    EXPECT_GT(d.x() * f.normal.y() - d.y() * f.normal.x(), 0.0);  // the normal on one fixed side
  }
}

}  // namespace
}  // namespace mvp
