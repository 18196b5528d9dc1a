#include "sim/tour_generator.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "floorplan/raster_plan_loader.hpp"

namespace mvp::sim {
namespace {

// A 20 x 12 m building at 2 cm/px whose facade is piers with 1.8 m window gaps (as Hilti's
// masks_with_windows draw it), a 2 m entrance, and one interior wall with a 1.5 m corridor beside it.
FloorPlan openFacadeBuilding() {
  const int margin = 150, w = 1000, h = 600, pier = 40, gap = 90;
  cv::Mat img(h + 2 * margin, w + 2 * margin, CV_8UC1, cv::Scalar(255));
  for (int x = margin; x < margin + w; x += pier + gap) {
    cv::rectangle(img, cv::Rect(x, margin, pier, 15), cv::Scalar(0), cv::FILLED);
    if (x < margin + 400 || x > margin + 500) cv::rectangle(img, cv::Rect(x, margin + h - 15, pier, 15), cv::Scalar(0), cv::FILLED);
  }
  for (int y = margin; y < margin + h; y += pier + gap) {
    cv::rectangle(img, cv::Rect(margin, y, 15, pier), cv::Scalar(0), cv::FILLED);
    cv::rectangle(img, cv::Rect(margin + w - 15, y, 15, pier), cv::Scalar(0), cv::FILLED);
  }
  cv::rectangle(img, cv::Rect(margin + 300, margin + 75, 12, 450), cv::Scalar(0), cv::FILLED);
  return rasterPlanFromImage(img, 0.02, Eigen::Vector2d::Zero(), "open_facade");
}

TEST(TourGenerator, StaysInsideABuildingWhoseFacadeHasOpenWindows) {
  const FloorPlan plan = openFacadeBuilding();
  TourParams params;
  params.waypoints = 6;
  const std::vector<StampedPose> tour = generateTour(plan, params, 3, 0.0, 60.0, 0.0);
  ASSERT_GT(tour.size(), 100u);
  // The building's footprint is x in [3, 23] m, y in [3, 15] m (the image's bottom-left is the origin).
  for (const StampedPose& pose : tour) {
    const Eigen::Vector3d p = pose.pose.translation();
    EXPECT_GT(p.x(), 3.0);
    EXPECT_LT(p.x(), 23.0);
    EXPECT_GT(p.y(), 3.0);
    EXPECT_LT(p.y(), 15.0);
  }
}

}  // namespace
}  // namespace mvp::sim
