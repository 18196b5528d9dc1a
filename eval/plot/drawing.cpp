#include "eval/plot/drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace mvp::eval::draw {

cv::Size textSize(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline);
}

void text(cv::Mat& image, const std::string& text, cv::Point anchor, double scale, const cv::Scalar& colour,
          Align align, int thickness) {
  const cv::Size size = textSize(text, scale, thickness);
  if (align == Align::kCentre) anchor.x -= size.width / 2;
  if (align == Align::kRight) anchor.x -= size.width;
  cv::putText(image, text, anchor, kFont, scale, colour, thickness, cv::LINE_AA);
}

double niceStep(double range, int ticks) {
  const double raw = range / std::max(1, ticks);
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double mantissa = raw / power;
  const double nice = mantissa < 1.5 ? 1.0 : mantissa < 3.5 ? 2.0 : mantissa < 7.5 ? 5.0 : 10.0;
  return nice * power;
}

std::string tickLabel(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : std::min(9, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, std::abs(value) < 0.5 * step * 1e-6 ? 0.0 : value);
  return buffer;
}

void dashedLine(cv::Mat& image, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour, int thickness,
                double dash_px, double gap_px) {
  const cv::Point2d d = b - a;
  const double length = std::hypot(d.x, d.y);
  if (length < 1e-9) return;
  const cv::Point2d unit = d / length;
  for (double s = 0.0; s < length; s += dash_px + gap_px) {
    const double e = std::min(length, s + dash_px);
    cv::line(image, a + unit * s, a + unit * e, colour, thickness, cv::LINE_AA);
  }
}

void polyline(cv::Mat& image, const std::vector<cv::Point>& points, const cv::Scalar& colour, int thickness) {
  if (points.size() < 2) return;
  cv::polylines(image, std::vector<std::vector<cv::Point>>{points}, false, colour, thickness, cv::LINE_AA);
}

}  // namespace mvp::eval::draw
