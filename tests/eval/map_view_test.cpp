#include "eval/plot/map_view.hpp"

#include <gtest/gtest.h>

namespace mvp::eval {
namespace {

TEST(MapView, OneScaleForBothAxesWithYUp) {
  PlanBounds bounds;
  bounds.add({0, 0});
  bounds.add({20, 10});
  const MapView view(bounds, cv::Rect(100, 50, 1000, 1000));
  EXPECT_DOUBLE_EQ(view.pixelsPerMetre(), 50.0);  // width limits: 1000 px / 20 m
  const cv::Point2d origin = view.toPixelExact({0, 0});
  const cv::Point2d corner = view.toPixelExact({20, 10});
  EXPECT_DOUBLE_EQ(origin.x, 100.0);
  EXPECT_DOUBLE_EQ(corner.x, 1100.0);
  EXPECT_GT(origin.y, corner.y);  // +y is up
  EXPECT_DOUBLE_EQ(origin.y - corner.y, 500.0);
  const Eigen::Vector2d back = view.toPlan(view.toPixelExact({3.5, 7.25}));
  EXPECT_NEAR(back.x(), 3.5, 1e-12);
  EXPECT_NEAR(back.y(), 7.25, 1e-12);
  EXPECT_NEAR(view.left(), 0.0, 1e-12);
  EXPECT_NEAR(view.right(), 20.0, 1e-12);
  EXPECT_NEAR(view.top() - view.bottom(), 20.0, 1e-12);  // the square panel shows 20 m of y, centred
}

}  // namespace
}  // namespace mvp::eval
