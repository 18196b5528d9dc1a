// Generated tours: they stay inside buildings whose facades are drawn with open windows, cross thin
// walls straight through their thickness and never through thick ones, and the
// generated cam0 attitude follows the convention of the real Hilti ground truth: the sensors are
// mounted upside down, so cam0's image-down axis (+y) points up and raw frames show the ceiling in the
// lower half (the sample frames in ../shared were rotated upright by hand).
#include "sim/tour_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/io/tum.hpp"
#include "sim/door_cuts.hpp"
#include "floorplan/raster_plan_loader.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::sim {
namespace {

TEST(TourGenerator, Cam0ImageDownAxisPointsUpAsInTheHiltiGroundTruth) {
  MVP_SHARED_DATA_OR_SKIP(path, "hilti2026/groundtruth/floor_1_2025-05-05_run_1.txt");
  const std::vector<StampedPose> ground_truth = readTum(path);
  ASSERT_FALSE(ground_truth.empty());
  double up = 0;
  double elevation = 0;
  for (const StampedPose& pose : ground_truth) {
    up += pose.pose.rotation()(2, 1);
    elevation += pose.pose.rotation()(2, 2);
  }
  up /= static_cast<double>(ground_truth.size());
  elevation /= static_cast<double>(ground_truth.size());
  EXPECT_GT(up, 0.8);
  const Eigen::Matrix3d generated = cam0Attitude(0.7, 20.0 * M_PI / 180.0);
  EXPECT_GT(generated(2, 1), 0.8);
  EXPECT_NEAR(generated(2, 2), elevation, 0.15);  // the optical axis pitched up, as carried on site
}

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

TEST(TourGenerator, AStartTurnRotatesInPlaceWhileStanding) {
  const FloorPlan plan = openFacadeBuilding();
  TourParams params;
  params.waypoints = 6;
  params.start_turn_deg = 360.0;
  const std::vector<StampedPose> tour = generateTour(plan, params, 3, 0.0, 20.0, 0.0);
  const auto at = [&](double t) {
    return *std::min_element(tour.begin(), tour.end(), [&](const StampedPose& a, const StampedPose& b) {
      return std::abs(a.t - t) < std::abs(b.t - t);
    });
  };
  // 0.9 rad/s: half a turn after 3.5 s, standing on the spot (gait bob and sway only while walking).
  const Eigen::Matrix3d R0 = at(0.0).pose.rotation(), R_half = at(M_PI / 0.9).pose.rotation();
  EXPECT_LT((R0.col(2) + R_half.col(2)).head<2>().norm(), 0.1);
  EXPECT_LT((at(0.0).pose.translation() - at(5.0).pose.translation()).norm(), 1e-9);
  // After the full turn the tour walks on.
  EXPECT_GT((at(0.0).pose.translation() - at(16.0).pose.translation()).norm(), 1.0);
}

TEST(TourGenerator, AFastTurnAddsItsAngleInItsIntervalOnly) {
  const FloorPlan plan = openFacadeBuilding();
  TourParams params;
  params.waypoints = 6;
  const std::vector<StampedPose> plain = generateTour(plan, params, 3, 0.0, 20.0, 0.0);
  params.fast_turns = {{12.0, 90.0, 0.5}};
  const std::vector<StampedPose> whipped = generateTour(plan, params, 3, 0.0, 20.0, 0.0);
  ASSERT_EQ(plain.size(), whipped.size());
  const auto yawDifference = [&](double t) {
    const std::size_t i = static_cast<std::size_t>(std::lround(t * 100.0));
    const Eigen::Vector3d a = plain[i].pose.rotation().col(2), b = whipped[i].pose.rotation().col(2);
    return std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y()) * 180.0 / M_PI;
  };
  EXPECT_NEAR(yawDifference(11.9), 0.0, 1e-6);
  EXPECT_NEAR(yawDifference(12.25), 45.0, 1.0);  // half way through the 1 - cos profile
  EXPECT_NEAR(yawDifference(13.0), 90.0, 1e-6);
  // The path is the same: only the heading turns.
  EXPECT_LT((plain[1500].pose.translation() - whipped[1500].pose.translation()).norm(), 1e-9);
}

TEST(TourGenerator, AReturningTourComesBackToWhereItStarted) {
  const FloorPlan plan = openFacadeBuilding();
  TourParams params;
  params.waypoints = 2;
  const auto nearestReturn = [&](bool return_to_start) {
    params.return_to_start = return_to_start;
    const std::vector<StampedPose> tour = generateTour(plan, params, 3, 0.0, 300.0, 0.0);
    double nearest = 1e9;
    for (std::size_t i = tour.size() / 2; i < tour.size(); ++i) {
      nearest = std::min(nearest, (tour[i].pose.translation() - tour.front().pose.translation()).head<2>().norm());
    }
    return nearest;
  };
  // In the second half of the walk (which then goes back and forth at its end, corridor reversals).
  EXPECT_LT(nearestReturn(true), 1.0);
  EXPECT_GT(nearestReturn(false), 2.0);
}

// A 16 x 8 m building at 2 cm/px with 0.5 m outer walls, split at x = 8 m by a partition `partition_px`
// wide with no opening.
FloorPlan twoRoomBuilding(int partition_px) {
  const int margin = 100, w = 800, h = 400, outer = 25;
  cv::Mat img(h + 2 * margin, w + 2 * margin, CV_8UC1, cv::Scalar(255));
  cv::rectangle(img, cv::Rect(margin - outer, margin - outer, w + 2 * outer, h + 2 * outer), cv::Scalar(0), cv::FILLED);
  cv::rectangle(img, cv::Rect(margin, margin, w, h), cv::Scalar(255), cv::FILLED);
  cv::rectangle(img, cv::Rect(margin + w / 2 - partition_px / 2, margin, partition_px, h), cv::Scalar(0), cv::FILLED);
  return rasterPlanFromImage(img, 0.02, Eigen::Vector2d::Zero(), "two_rooms");
}

std::vector<Eigen::Vector2d> positionsOf(const std::vector<StampedPose>& tour) {
  std::vector<Eigen::Vector2d> path;
  for (const StampedPose& pose : tour) path.push_back(pose.pose.translation().head<2>());
  return path;
}

TEST(TourGenerator, CrossesAThinWallStraightThroughItsThickness) {
  const FloorPlan plan = twoRoomBuilding(5);  // 0.10 m
  TourParams params;
  params.waypoints = 8;
  int crossings = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    FloorPlan cut = plan;
    cut.walls = plan.walls.clone();
    const std::vector<DoorCut> doors = cutDoors(positionsOf(generateTour(plan, params, seed, 0.0, 90.0, 0.0)), 0.9, &cut);
    for (const DoorCut& door : doors) {
      // Through the partition (x = 10 m with the margin), across it: no slanted cut, no walk along its inside.
      EXPECT_NEAR(door.centre.x(), 10.0, 0.1) << "seed " << seed;
      EXPECT_GT(std::abs(door.axis.x()), std::cos(25.0 * M_PI / 180.0)) << "seed " << seed;
      EXPECT_LT(2.0 * door.half_depth, 0.10 + 0.06) << "seed " << seed;
    }
    crossings += static_cast<int>(doors.size());
  }
  EXPECT_GT(crossings, 0);
}

TEST(TourGenerator, NeverWalksThroughAThickWallToAWaypointItCannotReach) {
  const FloorPlan plan = twoRoomBuilding(25);  // 0.5 m: not crossable, so the two rooms are not connected
  TourParams params;
  params.waypoints = 8;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const std::vector<StampedPose> tour = generateTour(plan, params, seed, 0.0, 60.0, 0.0);
    ASSERT_GT(tour.size(), 100u);
    const double x0 = tour.front().pose.translation().x();
    for (const StampedPose& pose : tour) {
      const Eigen::Vector3d p = pose.pose.translation();
      ASSERT_FALSE(plan.isWall(p.x(), p.y())) << "seed " << seed << " at " << p.transpose();
      ASSERT_EQ(p.x() < 10.0, x0 < 10.0) << "seed " << seed << " t " << pose.t << " " << p.transpose() << " x0 " << x0;  // stays in the room it started in
    }
  }
}

TEST(TourGenerator, AnOutlineGapWiderThanARampKeepsALevelOpenToTheOutsideInside) {
  // The building as one room with a 6 m opening in its bottom wall, as a parking level's vehicle ramp.
  FloorPlan plan = twoRoomBuilding(0);
  cv::rectangle(plan.walls, cv::Rect(150, 475, 300, 50), cv::Scalar(0), cv::FILLED);
  TourParams params;
  params.waypoints = 4;
  EXPECT_THROW(generateTour(plan, params, 1, 0.0, 30.0, 0.0), Error);  // all outside at the 3 m default
  params.outline_gap_m = 8.0;
  for (const StampedPose& pose : generateTour(plan, params, 1, 0.0, 30.0, 0.0)) {
    EXPECT_GT(pose.pose.translation().y(), 2.0);  // never out through the opening
  }
}

}  // namespace
}  // namespace mvp::sim
