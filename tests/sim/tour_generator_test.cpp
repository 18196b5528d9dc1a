// The generated cam0 attitude follows the convention of the real Hilti ground truth: the sensors are
// mounted upside down, so cam0's image-down axis (+y) points up and raw frames show the ceiling in the
// lower half (the sample frames in ../shared were rotated upright by hand).
#include "sim/tour_generator.hpp"

#include <gtest/gtest.h>

#include "core/io/tum.hpp"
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

}  // namespace
}  // namespace mvp::sim
