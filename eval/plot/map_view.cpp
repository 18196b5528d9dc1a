#include "eval/plot/map_view.hpp"

#include <algorithm>
#include <cmath>

namespace mvp::eval {

MapView::MapView(const PlanBounds& bounds, const cv::Rect& panel) : panel_(panel) {
  const Eigen::Vector2d size = (bounds.max - bounds.min).cwiseMax(Eigen::Vector2d::Constant(1e-3));
  scale_ = std::min(panel.width / size.x(), panel.height / size.y());
  centre_ = 0.5 * (bounds.min + bounds.max);
}

cv::Point2d MapView::toPixelExact(const Eigen::Vector2d& p) const {
  return {panel_.x + 0.5 * panel_.width + (p.x() - centre_.x()) * scale_,
          panel_.y + 0.5 * panel_.height - (p.y() - centre_.y()) * scale_};
}

cv::Point MapView::toPixel(const Eigen::Vector2d& p) const {
  const cv::Point2d exact = toPixelExact(p);
  return {static_cast<int>(std::lround(exact.x)), static_cast<int>(std::lround(exact.y))};
}

Eigen::Vector2d MapView::toPlan(const cv::Point2d& pixel) const {
  return {centre_.x() + (pixel.x - panel_.x - 0.5 * panel_.width) / scale_,
          centre_.y() - (pixel.y - panel_.y - 0.5 * panel_.height) / scale_};
}

}  // namespace mvp::eval
