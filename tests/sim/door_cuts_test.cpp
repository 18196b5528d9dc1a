#include "sim/door_cuts.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "floorplan/raster_plan_loader.hpp"

namespace mvp::sim {
namespace {

// A 6 x 4 m room split by a 12 cm wall at x = 3 m.
FloorPlan splitRoom() {
  cv::Mat gray(400, 600, CV_8UC1, cv::Scalar(255));
  cv::rectangle(gray, cv::Point(300, 0), cv::Point(311, 399), cv::Scalar(0), cv::FILLED);
  return rasterPlanFromImage(gray, 0.01, {0, 0}, "split room");
}

TEST(DoorCuts, APathThroughAWallGetsOneDoorAndThenRunsInFreeSpace) {
  FloorPlan plan = splitRoom();
  const std::vector<Eigen::Vector2d> path{{1.0, 2.0}, {5.0, 2.1}};
  ASSERT_TRUE(plan.isWall(3.05, 2.05));
  const std::vector<DoorCut> doors = cutDoors(path, 1.0, &plan);
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_NEAR(doors[0].centre.x(), 3.055, 0.03);
  EXPECT_NEAR(doors[0].half_width, 0.5, 1e-12);
  EXPECT_NEAR(doors[0].half_depth, 0.06, 0.03);
  for (double x = 1.0; x <= 5.0; x += 0.005) EXPECT_FALSE(plan.isWall(x, 2.0 + 0.025 * (x - 1.0))) << x;
  // The opening is door-sized: the wall stays 0.6 m beside the path.
  EXPECT_TRUE(plan.isWall(3.05, 2.7));
  EXPECT_TRUE(plan.isWall(3.05, 1.4));
}

TEST(DoorCuts, AWallCrossedAtFortyFiveDegreesGetsASquareOpening) {
  FloorPlan plan = splitRoom();
  const std::vector<Eigen::Vector2d> path{{1.0, 0.0}, {5.0, 4.0}};  // crosses x = 3.055 at y = 2.055
  const std::vector<DoorCut> doors = cutDoors(path, 1.0, &plan);
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_GT(doors[0].axis.x(), std::cos(3.0 * M_PI / 180.0));  // the wall's normal, not the walk's 45 deg
  EXPECT_NEAR(doors[0].half_depth, 0.06, 0.01);
  EXPECT_NEAR(doors[0].centre.x(), 3.055, 0.01);
  for (double x = 1.0; x <= 5.0; x += 0.005) EXPECT_FALSE(plan.isWall(x, x - 1.0)) << x;
  // Square: 0.5 m either side of the crossing along the wall, where an opening cut along the walk reached
  // 0.71 m.
  EXPECT_FALSE(plan.isWall(3.05, 2.055 + 0.45));
  EXPECT_FALSE(plan.isWall(3.05, 2.055 - 0.45));
  EXPECT_TRUE(plan.isWall(3.05, 2.055 + 0.6));
  EXPECT_TRUE(plan.isWall(3.05, 2.055 - 0.6));
}

TEST(DoorCuts, AWallCrossedNearlySquareKeepsThePathsAxis) {
  FloorPlan plan = splitRoom();
  const std::vector<Eigen::Vector2d> path{{1.0, 2.0}, {5.0, 2.1}};
  const std::vector<DoorCut> doors = cutDoors(path, 1.0, &plan);
  ASSERT_EQ(doors.size(), 1u);
  const Eigen::Vector2d walk = (path[1] - path[0]).normalized();
  EXPECT_NEAR(doors[0].axis.dot(walk), 1.0, 1e-9);
}

TEST(DoorCuts, APathInFreeSpaceCutsNothing) {
  FloorPlan plan = splitRoom();
  EXPECT_TRUE(cutDoors({{0.5, 0.5}, {2.5, 3.5}}, 1.0, &plan).empty());
}

}  // namespace
}  // namespace mvp::sim
