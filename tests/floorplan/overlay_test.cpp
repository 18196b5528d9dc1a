#include "floorplan/overlay.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

TEST(Overlay, DrawsFacesInClassColoursOverTheRaster) {
  FloorPlan plan;
  plan.walls = cv::Mat(100, 200, CV_8UC1, cv::Scalar(0));
  plan.walls(cv::Rect(0, 40, 200, 10)).setTo(255);
  plan.resolution_m = 0.01;
  WallFace f;
  f.wall_class = WallClass::Exterior, f.p0 = {0.2, 0.5}, f.p1 = {1.8, 0.5}, f.normal = {0, 1};
  const cv::Mat image = drawFaceOverlay(plan, {f});
  ASSERT_EQ(image.size(), plan.walls.size());
  const cv::Vec3b on_face = image.at<cv::Vec3b>(cv::Point(100, 49));  // plan y 0.5 -> row 49
  EXPECT_GT(on_face[2], 150);                                         // red
  EXPECT_LT(on_face[0], 100);
  EXPECT_EQ(image.at<cv::Vec3b>(cv::Point(5, 42)), cv::Vec3b(175, 175, 175));  // wall, no face
  EXPECT_EQ(image.at<cv::Vec3b>(cv::Point(5, 5)), cv::Vec3b(255, 255, 255));   // free
  const std::string path = test::scratchDir() + "/overlay.png";
  writeFaceOverlay(path, plan, {f});
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_THROW(writeFaceOverlay("/nonexistent-dir/x.png", plan, {f}), Error);
}

TEST(Overlay, WithoutARasterDrawsOnACanvasAroundTheFaces) {
  WallFace f;
  f.p0 = {10, 10}, f.p1 = {14, 10}, f.normal = {0, 1};
  const cv::Mat image = drawFaceOverlay(FloorPlan{}, {f});
  EXPECT_EQ(image.cols, 301);  // 4 m + 2 x 1 m margin at 2 cm/px
}

}  // namespace
}  // namespace mvp
