#include "sim/site_renderer.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "floorplan/raster_plan_loader.hpp"
#include "sim/plan_extrusion.hpp"
#include "sim/semantic_classes.hpp"
#include "sim/sim_rig.hpp"
#include "sim/tour_generator.hpp"

namespace mvp::sim {
namespace {

const std::string kRigDir = std::string(MVP_SOURCE_DIR) + "/configs/scenarios/demo_rig/";

struct Room {
  SiteModel model;
  SimRig rig;
};

// A 6 x 4 m room with 20 cm walls and a column, rendered at a tiny resolution (scale 0.08: 118 x 115).
Room makeRoom() {
  cv::Mat gray(500, 700, CV_8UC1, cv::Scalar(0));
  cv::rectangle(gray, cv::Point(50, 50), cv::Point(649, 449), cv::Scalar(255), cv::FILLED);
  cv::rectangle(gray, cv::Point(450, 200), cv::Point(489, 239), cv::Scalar(0), cv::FILLED);
  const FloorPlan plan = rasterPlanFromImage(gray, 0.01, {0, 0}, "room");
  Room room;
  extrudePlanWalls(plan, 0.0, 3.0, 1, &room.model);
  addFloorAndCeiling(plan, 0.0, 3.0, &room.model);
  room.rig = loadSimRig(kRigDir + "imucam.yaml", kRigDir + "imu.yaml", "", 0.08);
  return room;
}

SE3 cameraInRoom(double yaw) { return SE3(cam0Attitude(yaw, 0.3), Eigen::Vector3d(2.5, 2.5, 1.3)); }

TEST(SiteRenderer, SeesWallsFloorAndCeilingWithLabelsInsideTheMask) {
  const Room room = makeRoom();
  AppearanceParams appearance;
  appearance.label_noise.confusion_rate = 0;
  appearance.label_noise.boundary_bleed_px = 0;
  const SiteRenderer renderer(room.model, room.rig.rig.cameras, appearance, 1, {2});
  const RigCamera& cam0 = room.rig.rig.camera(0);
  const RenderedView view = renderer.render(0, cameraInRoom(0.0), 0);
  ASSERT_EQ(view.image.size(), cv::Size(cam0.model->width(), cam0.model->height()));
  ASSERT_EQ(view.labels.size(), view.image.size());
  int walls = 0, floors = 0, ceilings = 0, void_inside = 0;
  for (int v = 0; v < view.labels.rows; ++v) {
    for (int u = 0; u < view.labels.cols; ++u) {
      const auto l = view.labels.at<unsigned char>(v, u);
      const bool valid = cam0.valid_mask.at<unsigned char>(v, u) != 0;
      if (!valid) {
        EXPECT_EQ(l, coco::kVoid);
        EXPECT_EQ(view.image.at<unsigned char>(v, u), 0);
        continue;
      }
      walls += l == coco::kWall;
      floors += l == coco::kFloor;
      ceilings += l == coco::kCeiling;
      void_inside += l == coco::kVoid;
    }
  }
  const int valid = cv::countNonZero(cam0.valid_mask);
  EXPECT_GT(walls, valid / 5);
  EXPECT_GT(floors, valid / 20);
  EXPECT_GT(ceilings, valid / 20);
  EXPECT_EQ(void_inside, 0);  // a closed room: every ray hits something
  const double mean = cv::mean(view.image, cam0.valid_mask)[0];
  EXPECT_GT(mean, 40.0);
  EXPECT_LT(mean, 200.0);
  int seen_runs = 0;
  for (const int pixels : view.wall_run_pixels) seen_runs += pixels > 0;
  EXPECT_GE(seen_runs, 2);
}

TEST(SiteRenderer, BackToBackCamerasSeeOppositeSidesAndNoiseIsDeterministic) {
  const Room room = makeRoom();
  const SiteRenderer renderer(room.model, room.rig.rig.cameras, AppearanceParams{}, 1, {1});
  const RenderedView a = renderer.render(0, cameraInRoom(0.5), 3);
  const RenderedView b = renderer.render(0, cameraInRoom(0.5), 3);
  const RenderedView c = renderer.render(0, cameraInRoom(0.5), 4);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(a.labels, b.labels, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_L1), 0.0);  // sensor noise differs between frames
  // The column at x ~ 4.7 m is ahead of cam0 (looking +x) and behind cam1.
  const SE3 T_cam0 = cameraInRoom(0.0);
  const SE3 T_cam1 = T_cam0 * room.rig.rig.camera(0).T_imu_cam.inverse() * room.rig.rig.camera(1).T_imu_cam;
  const auto columnPixels = [](const RenderedView& view) {
    return cv::countNonZero(view.labels == coco::kBuildingOther);
  };
  const RenderedView front = renderer.render(0, T_cam0, 0);
  const RenderedView back = renderer.render(1, T_cam1, 0);
  EXPECT_GT(columnPixels(front), 5);
  EXPECT_LT(columnPixels(back), columnPixels(front) / 4 + 3);
}

TEST(SiteRenderer, CeilingIsInTheLowerHalfAsInRawHiltiFrames) {
  const Room room = makeRoom();
  const SiteRenderer renderer(room.model, room.rig.rig.cameras, AppearanceParams{}, 1, {1});
  const RenderedView view = renderer.render(0, cameraInRoom(0.5), 0);
  const int half = view.labels.rows / 2;
  const cv::Mat ceiling = view.labels == coco::kCeiling;
  const int upper = cv::countNonZero(ceiling.rowRange(0, half));
  const int lower = cv::countNonZero(ceiling.rowRange(half, ceiling.rows));
  EXPECT_GT(lower, 3 * upper + 10);
}

TEST(SiteRenderer, OutputIsBitIdenticalForAnyThreadCount) {
  const Room room = makeRoom();
  const SiteRenderer single(room.model, room.rig.rig.cameras, AppearanceParams{}, 5, {1});
  const RenderedView reference = single.render(0, cameraInRoom(1.0), 9);
  for (const int threads : {2, 3, 7}) {
    const SiteRenderer multi(room.model, room.rig.rig.cameras, AppearanceParams{}, 5, {threads});
    const RenderedView view = multi.render(0, cameraInRoom(1.0), 9);
    EXPECT_EQ(cv::norm(reference.image, view.image, cv::NORM_INF), 0.0) << threads << " threads";
    EXPECT_EQ(cv::norm(reference.labels, view.labels, cv::NORM_INF), 0.0) << threads << " threads";
    EXPECT_EQ(reference.wall_run_pixels, view.wall_run_pixels) << threads << " threads";
  }
}

// Sum of squared differences between horizontal neighbours in the middle of the image (away from the
// image circle's rim, which no turn moves): what a smear of the image lowers by its length (an edge
// spread over n pixels keeps 1/n of it), where a few sharp copies of the image keep 1/copies.
double horizontalGradientEnergy(const cv::Mat& image) {
  cv::Mat dx;
  cv::Sobel(image(cv::Rect(image.cols / 4, image.rows / 4, image.cols / 2, image.rows / 2)), dx, CV_64F, 1, 0, 1);
  return dx.dot(dx);
}

// A 30 deg turn during the exposure (a whip turn: 1500 deg/s over 20 ms) smears the image over ~18 px
// at this resolution (1.7 deg a pixel): its horizontal gradient energy falls to a small fraction of the
// sharp image's, well below what four sharp copies of it keep.
TEST(SiteRenderer, AFastTurnSmearsTheImageRatherThanCopyingIt) {
  const Room room = makeRoom();
  AppearanceParams appearance;
  appearance.noise_sigma = 0.0;  // sensor noise would add gradients to both alike
  appearance.shot_noise = 0.0;
  appearance.motion_blur_exposure_s = 0.02;
  const SiteRenderer renderer(room.model, room.rig.rig.cameras, appearance, 1, {1});
  const SE3 start = cameraInRoom(0.5);
  const SE3 end = cameraInRoom(0.5 + 30.0 * M_PI / 180.0);
  const double sharp = horizontalGradientEnergy(renderer.render(0, start, 0).image);
  const double blurred = horizontalGradientEnergy(renderer.render(0, start, 0, &end).image);
  EXPECT_LT(blurred, 0.1 * sharp) << blurred / sharp;  // 0.066 (four copies: 0.142)
  // A still camera is not blurred by a blur setting.
  EXPECT_EQ(cv::norm(renderer.render(0, start, 0).image, renderer.render(0, start, 0, &start).image, cv::NORM_INF), 0.0);
}

TEST(SiteRenderer, LabelNoiseChangesSomeButFewLabels) {
  const Room room = makeRoom();
  AppearanceParams clean;
  clean.label_noise.confusion_rate = 0;
  clean.label_noise.boundary_bleed_px = 0;
  const SiteRenderer exact(room.model, room.rig.rig.cameras, clean, 1, {1});
  const SiteRenderer noisy(room.model, room.rig.rig.cameras, AppearanceParams{}, 1, {1});
  const RenderedView a = exact.render(0, cameraInRoom(0.2), 0);
  const RenderedView b = noisy.render(0, cameraInRoom(0.2), 0);
  const int changed = cv::countNonZero(a.labels != b.labels);
  const int valid = cv::countNonZero(room.rig.rig.camera(0).valid_mask);
  EXPECT_GT(changed, 0);
  EXPECT_LT(changed, valid / 4);
}

}  // namespace
}  // namespace mvp::sim
