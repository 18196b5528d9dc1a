#pragma once
// Maps plan coordinates (metres, +y up) into a rectangle of the canvas (pixels, +y down) at one scale
// for both axes, so that distances read the same in x and y.
#include <Eigen/Core>
#include <limits>
#include <opencv2/core.hpp>

namespace mvp::eval {

struct PlanBounds {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = -Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());

  void add(const Eigen::Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool valid() const { return (max.array() >= min.array()).all(); }
};

class MapView {
 public:
  // The view of `bounds` into `panel`: the smaller of the two axis scales, centred.
  MapView(const PlanBounds& bounds, const cv::Rect& panel);

  cv::Point toPixel(const Eigen::Vector2d& p) const;
  cv::Point2d toPixelExact(const Eigen::Vector2d& p) const;
  Eigen::Vector2d toPlan(const cv::Point2d& pixel) const;
  double pixelsPerMetre() const { return scale_; }
  const cv::Rect& panel() const { return panel_; }
  // Plan coordinates of the panel's left, right, bottom and top edges.
  double left() const { return toPlan({double(panel_.x), 0.0}).x(); }
  double right() const { return toPlan({double(panel_.x + panel_.width), 0.0}).x(); }
  double bottom() const { return toPlan({0.0, double(panel_.y + panel_.height)}).y(); }
  double top() const { return toPlan({0.0, double(panel_.y)}).y(); }

 private:
  cv::Rect panel_;
  double scale_ = 1.0;  // pixels per metre
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
};

}  // namespace mvp::eval
