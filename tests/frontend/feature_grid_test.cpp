#include "frontend/features/feature_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"

namespace mvp {
namespace {

TEST(FeatureGrid, RadiusQueryFindsExactlyTheKeypointsInTheDiscAndLevelRange) {
  std::vector<cv::KeyPoint> keypoints;
  for (int i = 0; i < 400; ++i) {
    cv::KeyPoint kp(static_cast<float>((i * 37) % 200) + 0.5f, static_cast<float>((i * 53) % 150) + 0.25f, 31.f);
    kp.octave = i % 4;
    keypoints.push_back(kp);
  }
  const FeatureGrid grid(200, 150, 16.0, keypoints);
  const Eigen::Vector2d center(90.0, 70.0);
  for (const double radius : {0.5, 7.0, 23.0, 300.0}) {
    std::vector<int> found = grid.query(center, radius, 1, 2);
    std::sort(found.begin(), found.end());
    std::vector<int> expected;
    for (std::size_t i = 0; i < keypoints.size(); ++i) {
      const double d = std::hypot(keypoints[i].pt.x - center.x(), keypoints[i].pt.y - center.y());
      if (d <= radius && keypoints[i].octave >= 1 && keypoints[i].octave <= 2) expected.push_back(static_cast<int>(i));
    }
    EXPECT_EQ(found, expected) << "radius " << radius;
  }
  EXPECT_TRUE(grid.query(Eigen::Vector2d(-500, -500), 10.0, 0, 7).empty());
  EXPECT_TRUE(FeatureGrid().query(center, 10.0, 0, 7).empty());
  EXPECT_THROW(FeatureGrid(200, 150, 0.0, keypoints), Error);
}

}  // namespace
}  // namespace mvp
