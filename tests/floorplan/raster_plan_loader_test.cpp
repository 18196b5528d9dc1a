#include "floorplan/raster_plan_loader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

// A 6 x 4 m building at 1 cm/px: a 20 cm exterior ring, a 10 cm partition at x = 3 m with a door gap,
// and a 40 cm column. Image rows go down, plan y goes up.
cv::Mat building() {
  cv::Mat img(400, 600, CV_8UC1, cv::Scalar(255));
  cv::rectangle(img, cv::Rect(50, 50, 500, 300), cv::Scalar(0), cv::FILLED);
  cv::rectangle(img, cv::Rect(70, 70, 460, 260), cv::Scalar(255), cv::FILLED);  // inside: 20 px walls
  cv::rectangle(img, cv::Rect(300, 70, 10, 160), cv::Scalar(0), cv::FILLED);     // partition, door below
  cv::rectangle(img, cv::Rect(420, 150, 40, 40), cv::Scalar(0), cv::FILLED);     // column
  return img;
}

const WallFace* findFace(const FloorPlan& plan, const Eigen::Vector2d& normal, const Eigen::Vector2d& near) {
  for (const auto& f : plan.faces) {
    if (f.normal.dot(normal) > 0.99 && f.distanceToSegment(near) < 0.02) return &f;
  }
  return nullptr;
}

TEST(RasterPlanLoader, FacesLieOnWallSurfacesWithNormalsIntoFreeSpace) {
  const FloorPlan plan = rasterPlanFromImage(building(), 0.01, Eigen::Vector2d::Zero(), "building");
  // The inner face of the left exterior wall: pixels 50..69 are wall, so its surface is x = 0.70 - 0.005.
  // Plan x of pixel column c is c * 0.01 (pixel centres), so the edge is at 0.695.
  const WallFace* left_inner = findFace(plan, {1, 0}, {0.695, 2.0});
  ASSERT_NE(left_inner, nullptr);
  EXPECT_NEAR(left_inner->p0.x(), 0.695, 0.005);
  EXPECT_NEAR(left_inner->length(), 2.6, 0.03);
  EXPECT_EQ(left_inner->wall_class, WallClass::Exterior);  // the other side of its wall is outside
  const WallFace* left_outer = findFace(plan, {-1, 0}, {0.495, 2.0});
  ASSERT_NE(left_outer, nullptr);
  EXPECT_EQ(left_outer->wall_class, WallClass::Exterior);
  // Partition faces: interior, both sides, with the right extent (rows 70..229 -> y 1.70..3.30).
  const WallFace* partition = findFace(plan, {-1, 0}, {2.995, 2.5});
  ASSERT_NE(partition, nullptr);
  EXPECT_EQ(partition->wall_class, WallClass::Interior);
  EXPECT_NEAR(partition->length(), 1.6, 0.03);
  ASSERT_NE(findFace(plan, {1, 0}, {3.095, 2.5}), nullptr);
  const WallFace* column = findFace(plan, {0, 1}, {4.40, 2.495});
  ASSERT_NE(column, nullptr);
  EXPECT_EQ(column->wall_class, WallClass::Column);
  for (const auto& f : plan.faces) {
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-9);
    const Eigen::Vector2d probe = f.midpoint() + 0.03 * f.normal;
    EXPECT_FALSE(plan.isWall(probe.x(), probe.y())) << "face " << f.id << " normal points into a wall";
  }
}

TEST(RasterPlanLoader, ReadsSidecarResolutionAndOrigin) {
  const std::string dir = test::scratchDir();
  cv::imwrite(dir + "/plan.png", building());
  std::ofstream(dir + "/plan.yaml") << "resolution: 0.02\norigin: [10.0, -5.0]\n";
  const FloorPlan plan = loadRasterPlan(dir + "/plan.png");
  EXPECT_DOUBLE_EQ(plan.resolution_m, 0.02);
  EXPECT_TRUE(plan.pixelToPlan(0, 399).isApprox(Eigen::Vector2d(10.0, -5.0)));
  EXPECT_NE(findFace(plan, {1, 0}, {10.0 + 0.02 * 69.5, -5.0 + 0.02 * 200}), nullptr);
}

TEST(RasterPlanLoader, RejectsUnknownSidecarKeys) {
  const std::string dir = test::scratchDir();
  cv::imwrite(dir + "/plan.png", building());
  std::ofstream(dir + "/plan.yaml") << "resolutoin: 0.02\n";
  EXPECT_THROW(loadRasterPlan(dir + "/plan.png"), Error);
}

TEST(RasterPlanLoader, ClearErrorsForUnusableRasters) {
  const std::string dir = test::scratchDir();
  auto expectError = [](const auto& call, const std::string& words) {
    try {
      call();
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectError([] { rasterPlanFromImage(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), 0.01, {0, 0}, "black"); }, "inverted");
  expectError([] { rasterPlanFromImage(cv::Mat(100, 100, CV_8UC1, cv::Scalar(255)), 0.01, {0, 0}, "white"); }, "no wall");
  expectError([] { rasterPlanFromImage(cv::Mat(), 0.01, {0, 0}, "empty"); }, "empty");
  expectError([] { rasterPlanFromImage(cv::Mat(10, 10, CV_16UC1, cv::Scalar(0)), 0.01, {0, 0}, "deep"); }, "8-bit");
  std::ofstream(dir + "/broken.png") << "not a png";
  expectError([&] { loadRasterPlan(dir + "/broken.png"); }, "readable");
  expectError([&] { loadRasterPlan(dir + "/missing.png"); }, "no such file");
  cv::Mat specks(100, 100, CV_8UC1, cv::Scalar(255));
  specks.at<unsigned char>(50, 50) = 0;
  expectError([&] { rasterPlanFromImage(specks, 0.01, {0, 0}, "specks"); }, "no straight wall face");
}

TEST(RasterPlanLoader, HiltiFloor1HasExteriorAndInteriorFaces) {
  MVP_SHARED_DATA_OR_SKIP(png, "hilti2026/floorplans/masks_with_windows/floor_1.png");
  const FloorPlan plan = loadRasterPlan(png);
  EXPECT_EQ(plan.cols(), 7351);
  EXPECT_EQ(plan.rows(), 4206);
  int counts[3] = {0, 0, 0};
  for (const auto& f : plan.faces) ++counts[static_cast<int>(f.wall_class)];
  EXPECT_GT(counts[0], 50);
  EXPECT_GT(counts[1], 50);
  EXPECT_GT(counts[2], 4);  // the free-standing columns
  EXPECT_GT(totalLength(plan.faces), 500.0);
  // The reference trajectory's start is in free space (ARCHITECTURE: bottom-left origin, +y up).
  EXPECT_FALSE(plan.isWall(36.59, 20.59));
}

}  // namespace
}  // namespace mvp
