#include "sim/raster_drawing.hpp"

#include <opencv2/imgproc.hpp>

namespace mvp::sim {

int fillOrientedRect(FloorPlan* plan, const Eigen::Vector2d& centre, const Eigen::Vector2d& axis, double half_along,
                     double half_across, unsigned char value) {
  const Eigen::Vector2d across(-axis.y(), axis.x());
  std::vector<cv::Point> corners;
  for (const auto& [a, b] : {std::pair{1, 1}, {1, -1}, {-1, -1}, {-1, 1}}) {
    const Eigen::Vector2d px = plan->planToPixel(centre + a * half_along * axis + b * half_across * across);
    corners.emplace_back(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
  }
  const cv::Rect bounds = cv::boundingRect(corners) & cv::Rect(0, 0, plan->cols(), plan->rows());
  if (bounds.empty()) return 0;
  const cv::Mat before = plan->walls(bounds).clone();
  cv::fillConvexPoly(plan->walls, corners, cv::Scalar(value));
  return cv::countNonZero(before != plan->walls(bounds));
}

}  // namespace mvp::sim
