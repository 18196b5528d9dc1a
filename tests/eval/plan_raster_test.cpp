#include "eval/plot/plan_raster.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::eval {
namespace {

TEST(PlanRaster, DefaultsAndSidecar) {
  const std::string dir = mvp::test::scratchDir();
  cv::imwrite(dir + "/floorplan.png", cv::Mat(40, 60, CV_8UC1, cv::Scalar(255)));
  const PlanRaster plain = loadPlanRaster(dir + "/floorplan.png", dir + "/floorplan.yaml");  // no sidecar
  EXPECT_EQ(plain.resolution_m, 0.01);
  EXPECT_EQ(plain.origin, Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(plain.widthMetres(), 0.6);
  std::ofstream(dir + "/floorplan.yaml") << "resolution: 0.05\norigin: [-1.5, 2]\nlayers: {walls: [A]}\n";
  const PlanRaster moved = loadPlanRaster(dir + "/floorplan.png", dir + "/floorplan.yaml");
  EXPECT_EQ(moved.resolution_m, 0.05);
  EXPECT_EQ(moved.origin, Eigen::Vector2d(-1.5, 2.0));
  EXPECT_DOUBLE_EQ(moved.heightMetres(), 2.0);
}

TEST(PlanRaster, ErrorsNameTheFile) {
  const std::string dir = mvp::test::scratchDir();
  EXPECT_THROW(loadPlanRaster(dir + "/none.png", ""), Error);
  cv::imwrite(dir + "/floorplan.png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)));
  std::ofstream(dir + "/floorplan.yaml") << "resolution: -1\n";
  EXPECT_THROW(loadPlanRaster(dir + "/floorplan.png", dir + "/floorplan.yaml"), Error);
  std::ofstream(dir + "/floorplan.yaml") << "origin: 3\n";
  EXPECT_THROW(loadPlanRaster(dir + "/floorplan.png", dir + "/floorplan.yaml"), Error);
}

}  // namespace
}  // namespace mvp::eval
