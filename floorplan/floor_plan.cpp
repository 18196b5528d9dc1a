#include "floorplan/floor_plan.hpp"

#include <cmath>

namespace mvp {

Eigen::Vector2d FloorPlan::pixelToPlan(double col, double row) const {
  return {origin_m.x() + col * resolution_m, origin_m.y() + (rows() - 1 - row) * resolution_m};
}

Eigen::Vector2d FloorPlan::planToPixel(const Eigen::Vector2d& p_plan) const {
  return {(p_plan.x() - origin_m.x()) / resolution_m, rows() - 1 - (p_plan.y() - origin_m.y()) / resolution_m};
}

std::optional<cv::Point> FloorPlan::pixelAt(const Eigen::Vector2d& p_plan) const {
  if (!hasRaster()) return std::nullopt;
  const Eigen::Vector2d px = planToPixel(p_plan);
  const double col = std::round(px.x());
  const double row = std::round(px.y());
  if (!(col >= 0 && row >= 0 && col < cols() && row < rows())) return std::nullopt;  // also rejects NaN
  return cv::Point(static_cast<int>(col), static_cast<int>(row));
}

bool FloorPlan::isWall(double x, double y) const {
  const auto px = pixelAt({x, y});
  return px && walls.at<unsigned char>(*px) != 0;
}

Eigen::Vector2d FloorPlan::rasterMin() const { return pixelToPlan(-0.5, rows() - 0.5); }
Eigen::Vector2d FloorPlan::rasterMax() const { return pixelToPlan(cols() - 0.5, -0.5); }

}  // namespace mvp
