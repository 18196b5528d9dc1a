#include "sim/window_cuts.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "floorplan/raster_plan_loader.hpp"
#include "sim/plan_extrusion.hpp"
#include "sim/semantic_classes.hpp"
#include "sim/sim_rig.hpp"
#include "sim/site_renderer.hpp"
#include "sim/tour_generator.hpp"

namespace mvp::sim {
namespace {

const std::string kRigDir = std::string(MVP_SOURCE_DIR) + "/configs/scenarios/demo_rig/";

// A 6 x 4 m room (inside x 0.5..6.5, y 0.5..4.5; the raster beyond is wall up to its 7 x 5 m edge) with a
// 1.5 m window through the wall at x = 6.5.
struct RoomWithWindow {
  FloorPlan plan;
  PlanRectangle window{6.45, 1.75, 7.05, 3.25, GeneratedLayer::Exterior};
  BuildingParams building;
  SiteModel model;

  RoomWithWindow() {
    cv::Mat gray(500, 700, CV_8UC1, cv::Scalar(0));
    cv::rectangle(gray, cv::Point(50, 50), cv::Point(649, 449), cv::Scalar(255), cv::FILLED);
    plan = rasterPlanFromImage(gray, 0.01, {0, 0}, "room");
    extrudePlanWalls(cutWindows(plan, {window}), 0.0, building.ceiling_height_m, 1, &model);
    addFloorAndCeiling(plan, 0.0, building.ceiling_height_m, &model);
    addSillsAndLintels({window}, building, &model);
  }
};

TEST(WindowCuts, ClearsOnlyTheWindowFromTheRaster) {
  const RoomWithWindow room;
  const FloorPlan cut = cutWindows(room.plan, {room.window});
  const cv::Mat removed = room.plan.walls != cut.walls;
  EXPECT_EQ(cv::countNonZero(cut.walls > room.plan.walls), 0);  // nothing added
  EXPECT_NEAR(cv::countNonZero(removed), 150 * 50, 300);  // 1.5 m x the 0.5 m wall
}

TEST(WindowCuts, TheCameraSeesBrightOutsideThroughTheOpeningBetweenSillAndLintel) {
  const RoomWithWindow room;
  const SimRig rig = loadSimRig(kRigDir + "imucam.yaml", kRigDir + "imu.yaml", "", 0.3);
  const SiteRenderer renderer(room.model, rig.rig.cameras, AppearanceParams{}, 1, {1});
  const SE3 T_world_cam(cam0Attitude(0.0, 0.0), Eigen::Vector3d(3.0, 2.5, 1.6));
  const RenderedView view = renderer.render(0, T_world_cam, 0);
  const auto pixelOf = [&](const Eigen::Vector3d& p_world) {
    Eigen::Vector2d uv;
    EXPECT_TRUE(rig.rig.camera(0).model->project(T_world_cam.inverse() * p_world, &uv));
    return cv::Point(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
  };
  const cv::Point opening = pixelOf({6.5, 2.5, 1.6});
  EXPECT_EQ(view.labels.at<std::uint8_t>(opening), coco::kWindow);
  EXPECT_GT(view.image.at<std::uint8_t>(opening), 240);
  EXPECT_EQ(view.labels.at<std::uint8_t>(pixelOf({6.5, 2.5, 0.45})), coco::kWall);  // the sill
  EXPECT_EQ(view.labels.at<std::uint8_t>(pixelOf({6.5, 2.5, 2.65})), coco::kWall);  // the lintel
  EXPECT_EQ(view.labels.at<std::uint8_t>(pixelOf({6.5, 1.0, 1.6})), coco::kWall);   // beside the window
}

}  // namespace
}  // namespace mvp::sim
