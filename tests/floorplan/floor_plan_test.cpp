#include "floorplan/floor_plan.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

FloorPlan smallPlan() {
  FloorPlan plan;
  plan.walls = cv::Mat(4, 6, CV_8UC1, cv::Scalar(0));
  plan.walls.at<unsigned char>(3, 0) = 255;  // bottom-left pixel
  plan.walls.at<unsigned char>(0, 5) = 255;  // top-right pixel
  plan.resolution_m = 0.5;
  plan.origin_m = {10.0, 20.0};
  return plan;
}

TEST(FloorPlan, BottomLeftPixelCentreIsTheOrigin) {
  const FloorPlan plan = smallPlan();
  EXPECT_TRUE(plan.pixelToPlan(0, 3).isApprox(Eigen::Vector2d(10.0, 20.0)));
  EXPECT_TRUE(plan.pixelToPlan(5, 0).isApprox(Eigen::Vector2d(12.5, 21.5)));  // +y up: row 0 is the top
}

TEST(FloorPlan, PixelAndPlanRoundTrip) {
  const FloorPlan plan = smallPlan();
  const Eigen::Vector2d p(11.3, 20.7);
  const Eigen::Vector2d px = plan.planToPixel(p);
  EXPECT_TRUE(plan.pixelToPlan(px.x(), px.y()).isApprox(p));
  EXPECT_EQ(*plan.pixelAt(p), cv::Point(3, 2));
}

TEST(FloorPlan, IsWallFollowsTheRasterAndIsFalseOutside) {
  const FloorPlan plan = smallPlan();
  EXPECT_TRUE(plan.isWall(10.0, 20.0));
  EXPECT_TRUE(plan.isWall(10.2, 19.8));  // same pixel, off-centre
  EXPECT_TRUE(plan.isWall(12.5, 21.5));
  EXPECT_FALSE(plan.isWall(10.5, 20.0));
  EXPECT_FALSE(plan.isWall(9.0, 20.0));
  EXPECT_FALSE(plan.isWall(std::nan(""), 20.0));
  EXPECT_FALSE(FloorPlan{}.isWall(0.0, 0.0));
}

TEST(FloorPlan, RasterExtentCoversPixelEdges) {
  const FloorPlan plan = smallPlan();
  EXPECT_TRUE(plan.rasterMin().isApprox(Eigen::Vector2d(9.75, 19.75)));
  EXPECT_TRUE(plan.rasterMax().isApprox(Eigen::Vector2d(12.75, 21.75)));
}

}  // namespace
}  // namespace mvp
