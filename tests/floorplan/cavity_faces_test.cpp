#include "floorplan/cavity_faces.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

WallFace face(int id, Eigen::Vector2d p0, Eigen::Vector2d p1, Eigen::Vector2d n,
              WallClass wall_class = WallClass::Exterior) {
  WallFace f;
  f.id = id, f.wall_class = wall_class, f.p0 = p0, f.p1 = p1, f.normal = n.normalized();
  return f;
}

// A facade seen from the room at x > 0.48: the 48 cm wall (faces 0 and 1), a 5 cm air gap, the cladding
// (faces 2 and 3). Face 2 looks at the gap's other side, face 1 looks into the gap from the wall.
std::vector<WallFace> facade() {
  return {face(0, {0.48, 4}, {0.48, 0}, {1, 0}), face(1, {0.0, 0}, {0.0, 4}, {-1, 0}),
          face(2, {-0.05, 4}, {-0.05, 0}, {1, 0}), face(3, {-0.18, 0}, {-0.18, 4}, {-1, 0})};
}

std::vector<int> ids(const std::vector<WallFace>& faces) {
  std::vector<int> out;
  for (const WallFace& f : faces) out.push_back(f.id);
  return out;
}

TEST(CavityFaces, BothSidesOfANarrowGapAreDroppedAndTheRoomAndOutsideFacesKept) {
  const std::vector<WallFace> faces = facade();
  EXPECT_DOUBLE_EQ(cavityFraction(faces[2], faces, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(cavityFraction(faces[1], faces, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(cavityFraction(faces[0], faces, 0.2), 0.0);  // the wall's own back face is behind it
  EXPECT_DOUBLE_EQ(cavityFraction(faces[3], faces, 0.2), 0.0);  // outside: nothing in front
  EXPECT_EQ(ids(withoutCavityFaces(faces, 0.2)), (std::vector<int>{0, 3}));
}

TEST(CavityFaces, AGapWiderThanTheWidthIsARoomAndZeroWidthKeepsEverything) {
  const std::vector<WallFace> faces = facade();
  EXPECT_EQ(ids(withoutCavityFaces(faces, 0.04)), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(ids(withoutCavityFaces(faces, 0.0)), (std::vector<int>{0, 1, 2, 3}));
}

TEST(CavityFaces, AnInteriorCavityStaysForAPartitionMayBeBuiltElsewhere) {
  // Two partitions 10 cm apart: the faces looking into the gap stay candidates.
  const std::vector<WallFace> faces{face(0, {0, 0}, {4, 0}, {0, 1}, WallClass::Interior),
                                    face(1, {4, 0.1}, {0, 0.1}, {0, -1}, WallClass::Interior)};
  EXPECT_DOUBLE_EQ(cavityFraction(faces[0], faces, 0.2), 1.0);
  EXPECT_EQ(ids(withoutCavityFaces(faces, 0.2)), (std::vector<int>{0, 1}));
}

TEST(CavityFaces, APartlyClosedFaceIsKeptAndOverlappingCoversCountOnce) {
  // A 4 m face with two overlapping opposite pieces 10 cm in front covering [0, 1.5] m: 37.5 %.
  const std::vector<WallFace> faces{face(0, {0, 0}, {4, 0}, {0, 1}), face(1, {1, 0.1}, {0, 0.1}, {0, -1}),
                                    face(2, {1.5, 0.1}, {0.5, 0.1}, {0, -1})};
  EXPECT_NEAR(cavityFraction(faces[0], faces, 0.2), 0.375, 1e-12);
  EXPECT_EQ(ids(withoutCavityFaces(faces, 0.2)).front(), 0);
}

TEST(CavityFaces, AFaceTurnedAwayOrBeyondTheEndsDoesNotClose) {
  // In front and near, but perpendicular; and anti-parallel but beside the face's extent.
  const std::vector<WallFace> faces{face(0, {0, 0}, {4, 0}, {0, 1}), face(1, {2, 0.1}, {2, 0.05}, {1, 0}),
                                    face(2, {6, 0.1}, {5, 0.1}, {0, -1})};
  EXPECT_DOUBLE_EQ(cavityFraction(faces[0], faces, 0.2), 0.0);
}

}  // namespace
}  // namespace mvp
