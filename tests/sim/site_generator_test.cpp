#include "sim/site_generator.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "floorplan/floor_plan_loader.hpp"
#include "floorplan/raster_plan_loader.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::sim {
namespace {

int countClass(const FloorPlan& plan, WallClass c) {
  int n = 0;
  for (const WallFace& f : plan.faces) n += f.wall_class == c;
  return n;
}

TEST(SiteGenerator, RasterFollowsTheHiltiConventionAndLoadsThroughThePlanLoader) {
  const std::string dir = test::scratchDir();
  GeneratedSiteParams params;
  params.width_m = 24;
  params.depth_m = 16;
  const GeneratedSite site = generateSite(params);
  const std::string png = writeGeneratedSite(site, dir);
  const cv::Mat raw = cv::imread(png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(raw.type(), CV_8UC1);
  EXPECT_EQ(raw.cols, 2800);  // 24 m + 2 x 2 m margin at 1 cm/px
  EXPECT_EQ(raw.rows, 2000);
  // Walls are 0, free is 255; the margin outside the facade is free.
  EXPECT_EQ(raw.at<unsigned char>(0, 0), 255);
  // The south facade (y in [2, 2.3] m) is on the bottom rows: origin bottom-left.
  EXPECT_EQ(raw.at<unsigned char>(raw.rows - 1 - 210, 1000), 0);

  const FloorPlan plan = loadRasterPlan(png);
  EXPECT_GT(plan.faces.size(), 20u);
  EXPECT_TRUE(plan.isWall(10.0, 2.1));
  EXPECT_FALSE(plan.isWall(1.0, 1.0));
  EXPECT_GT(countClass(plan, WallClass::Interior), 5);
}

TEST(SiteGenerator, DxfHasTheThreeWallLayersAndLoads) {
  const std::string dir = test::scratchDir();
  const GeneratedSite site = generateSite({});
  writeGeneratedSite(site, dir);
  const FloorPlan dxf = loadFloorPlan(dir + "/floorplan.dxf");
  EXPECT_GT(countClass(dxf, WallClass::Exterior), 3);
  EXPECT_GT(countClass(dxf, WallClass::Interior), 5);
  EXPECT_GT(countClass(dxf, WallClass::Column), 8);
  // The DXF and the raster describe the same walls.
  const FloorPlan png = loadRasterPlan(dir + "/floorplan.png");
  EXPECT_TRUE(dxf.isWall(10.0, 2.1));
  EXPECT_TRUE(png.isWall(10.0, 2.1));
}

TEST(SiteGenerator, IsDeterministicPerSeedAndVariesAcrossSeeds) {
  GeneratedSiteParams a;
  a.seed = 3;
  GeneratedSiteParams b = a;
  b.seed = 4;
  EXPECT_EQ(generateSite(a).solids.size(), generateSite(a).solids.size());
  EXPECT_EQ(generateSite(a).solids.front().x0, generateSite(a).solids.front().x0);
  const auto sa = generateSite(a).solids;
  const auto sb = generateSite(b).solids;
  bool differs = sa.size() != sb.size();
  for (std::size_t i = 0; !differs && i < sa.size(); ++i) differs = sa[i].x0 != sb[i].x0;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace mvp::sim
