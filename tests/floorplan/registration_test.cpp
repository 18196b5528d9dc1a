#include "floorplan/registration.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "floorplan/face_agreement.hpp"
#include "floorplan/floor_plan_loader.hpp"
#include "floorplan/plan_registration_pipeline.hpp"
#include "floorplan/raster_plan_loader.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

// An irregular synthetic plan (no symmetry to lock onto a wrong offset).
cv::Mat irregularPlan() {
  cv::Mat img(900, 1200, CV_8UC1, cv::Scalar(255));
  const cv::Rect walls[] = {{100, 100, 900, 20}, {100, 100, 20, 600}, {100, 680, 700, 20}, {980, 100, 20, 400},
                            {400, 120, 10, 300}, {600, 400, 300, 10}, {250, 500, 15, 180}, {820, 600, 40, 40}};
  for (const auto& r : walls) cv::rectangle(img, r, cv::Scalar(0), cv::FILLED);
  return img;
}

TEST(Registration, RecoversAKnownOffsetToTheCentimetre) {
  const FloorPlan raster = rasterPlanFromImage(irregularPlan(), 0.01, Eigen::Vector2d::Zero(), "synthetic");
  // "CAD" faces: the raster's own faces moved by a known offset; registration must undo it.
  const Eigen::Vector2d shift(-3.47, 1.23);
  std::vector<WallFace> cad = raster.faces;
  for (auto& f : cad) f.p0 -= shift, f.p1 -= shift;
  const PlanRegistration reg = registerToRaster(cad, raster);
  EXPECT_NEAR(reg.offset_m.x(), shift.x(), 0.01);
  EXPECT_NEAR(reg.offset_m.y(), shift.y(), 0.01);
  EXPECT_NEAR(reg.yaw_rad, 0.0, 0.1 * M_PI / 180.0);
  EXPECT_GT(reg.overlap, 0.95);
  EXPECT_GT(faceAgreement(reg.apply(cad), raster.faces, 0.02).fraction_within, 0.95);
}

TEST(Registration, NeedsFacesAndWalls) {
  const FloorPlan raster = rasterPlanFromImage(irregularPlan(), 0.01, Eigen::Vector2d::Zero(), "synthetic");
  EXPECT_THROW(registerToRaster({}, raster), Error);
  EXPECT_THROW(registerToRaster(raster.faces, FloorPlan{}), Error);
}

// The real CAD of Hilti floor 1 against its raster. SOURCE.md: map = dxf + (50.91, 3.27) m, +-0.02.
TEST(Registration, HiltiFloor1DxfLandsOnItsRaster) {
  MVP_SHARED_DATA_OR_SKIP(dxf, "hilti2026-floor1-dxf/floor_1.dxf");
  MVP_SHARED_DATA_OR_SKIP(png, "hilti2026/floorplans/masks_with_windows/floor_1.png");
  const FloorPlan cad = loadFloorPlan(dxf);
  const FloorPlan raster = loadRasterPlan(png);
  const RegisteredPlan registered = registerCadPlan(cad, raster);
  EXPECT_NEAR(registered.registration.offset_m.x(), 50.91, 0.03);
  EXPECT_NEAR(registered.registration.offset_m.y(), 3.27, 0.03);
  EXPECT_NEAR(registered.registration.yaw_rad, 0.0, 0.05 * M_PI / 180.0);
  const FaceAgreement agreement = faceAgreement(registered.faces, raster.faces, 0.05);
  EXPECT_GE(agreement.fraction_within, 0.95) << "of " << agreement.length_m << " m";
}

}  // namespace
}  // namespace mvp
