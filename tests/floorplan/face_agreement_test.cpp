#include "floorplan/face_agreement.hpp"

#include <gtest/gtest.h>

#include "floorplan/face_index.hpp"
#include "floorplan/face_side_check.hpp"

namespace mvp {
namespace {

WallFace face(Eigen::Vector2d p0, Eigen::Vector2d p1, Eigen::Vector2d n) {
  WallFace f;
  f.p0 = p0, f.p1 = p1, f.normal = n;
  return f;
}

TEST(FaceAgreement, CountsLengthWithinToleranceFacingTheSameWay) {
  const std::vector<WallFace> reference{face({0, 0}, {4, 0}, {0, 1})};
  // 3 m on the reference (3 cm off), 1 m beyond its end, and a 2 m face facing the other way.
  const std::vector<WallFace> faces{face({1, 0.03}, {5, 0.03}, {0, 1}), face({0, 0}, {2, 0}, {0, -1})};
  const FaceAgreement a = faceAgreement(faces, reference, 0.05);
  EXPECT_NEAR(a.length_m, 6.0, 1e-9);
  EXPECT_NEAR(a.fraction_within, 3.0 / 6.0, 0.01);
  EXPECT_NEAR(faceAgreement(faces, reference, 0.01).fraction_within, 0.0, 1e-9);
}

TEST(FaceIndex, NearestWithPredicate) {
  const std::vector<WallFace> faces{face({0, 0}, {4, 0}, {0, 1}), face({0, 0.5}, {4, 0.5}, {0, -1})};
  const FaceIndex index(faces, 1.0);
  EXPECT_EQ(*index.nearest({2, 0.1}, 1.0), 0u);
  EXPECT_EQ(*index.nearest({2, 0.1}, 1.0, [](const WallFace& f) { return f.normal.y() < 0; }), 1u);
  EXPECT_FALSE(index.nearest({20, 20}, 1.0));
}

TEST(FaceSideCheck, KeepsOnlyPiecesFacingFreeRasterSpace) {
  FloorPlan raster;
  raster.resolution_m = 0.01;
  raster.walls = cv::Mat(100, 400, CV_8UC1, cv::Scalar(0));
  raster.walls(cv::Rect(200, 0, 200, 100)).setTo(255);  // x >= 2 m is wall
  const auto pieces = keepFreeSidePieces({face({0.5, 0.5}, {3.5, 0.5}, {0, 1})}, raster);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_NEAR(pieces[0].p1.x(), 2.0, 0.02);
}

}  // namespace
}  // namespace mvp
