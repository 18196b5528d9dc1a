#include "eval/plot/map_panel.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "eval/plot/drawing.hpp"

namespace mvp::eval {

void drawPlanBackground(cv::Mat& canvas, const MapView& view, const PlanRaster& plan) {
  if (plan.image.empty()) return;
  const cv::Rect& panel = view.panel();
  // The panel's extent in raster pixels (column from x; row from y, flipped), clipped to the raster.
  const double col_left = (view.left() - plan.origin.x()) / plan.resolution_m;
  const double col_right = (view.right() - plan.origin.x()) / plan.resolution_m;
  const double row_top = plan.image.rows - (view.top() - plan.origin.y()) / plan.resolution_m;
  const double row_bottom = plan.image.rows - (view.bottom() - plan.origin.y()) / plan.resolution_m;
  // Clamped as doubles first: a diverged estimate can put the view far outside any int.
  const auto index = [](double value, int size) { return static_cast<int>(std::clamp(value, 0.0, double(size))); };
  const int c0 = index(std::floor(col_left), plan.image.cols);
  const int c1 = index(std::ceil(col_right), plan.image.cols);
  const int r0 = index(std::floor(row_top), plan.image.rows);
  const int r1 = index(std::ceil(row_bottom), plan.image.rows);
  if (c1 <= c0 || r1 <= r0) return;
  // Where that crop lands on the canvas; resize with area averaging so thin walls do not alias away.
  const double px_per_raster = view.pixelsPerMetre() * plan.resolution_m;
  const cv::Point2d top_left = view.toPixelExact(
      {plan.origin.x() + c0 * plan.resolution_m, plan.origin.y() + (plan.image.rows - r0) * plan.resolution_m});
  const int width = std::max(1, static_cast<int>(std::lround((c1 - c0) * px_per_raster)));
  const int height = std::max(1, static_cast<int>(std::lround((r1 - r0) * px_per_raster)));
  cv::Mat crop;
  cv::resize(plan.image(cv::Range(r0, r1), cv::Range(c0, c1)), crop, cv::Size(width, height), 0, 0,
             px_per_raster < 1.0 ? cv::INTER_AREA : cv::INTER_NEAREST);
  // Free space white, walls grey 110.
  cv::Mat light;
  crop.convertTo(light, CV_8U, 145.0 / 255.0, 110.0);
  cv::Mat bgr;
  cv::cvtColor(light, bgr, cv::COLOR_GRAY2BGR);
  const cv::Rect target(static_cast<int>(std::lround(top_left.x)), static_cast<int>(std::lround(top_left.y)), width,
                        height);
  const cv::Rect visible = target & panel;
  if (visible.empty()) return;
  bgr(cv::Rect(visible.x - target.x, visible.y - target.y, visible.width, visible.height)).copyTo(canvas(visible));
}

void drawMapAxes(cv::Mat& canvas, const MapView& view) {
  const cv::Rect& panel = view.panel();
  const double step = draw::niceStep(std::max(view.right() - view.left(), view.top() - view.bottom()), 8);
  for (double x = std::ceil(view.left() / step) * step; x <= view.right(); x += step) {
    const int px = view.toPixel({x, 0.0}).x;
    cv::line(canvas, {px, panel.y}, {px, panel.y + panel.height}, draw::colour::kGrid, 1);
    cv::line(canvas, {px, panel.y + panel.height}, {px, panel.y + panel.height + 6}, draw::colour::kFrame, 1);
    draw::text(canvas, draw::tickLabel(x, step), {px, panel.y + panel.height + 22}, 0.45, draw::colour::kText,
               draw::Align::kCentre);
  }
  for (double y = std::ceil(view.bottom() / step) * step; y <= view.top(); y += step) {
    const int py = view.toPixel({0.0, y}).y;
    cv::line(canvas, {panel.x, py}, {panel.x + panel.width, py}, draw::colour::kGrid, 1);
    cv::line(canvas, {panel.x - 6, py}, {panel.x, py}, draw::colour::kFrame, 1);
    draw::text(canvas, draw::tickLabel(y, step), {panel.x - 10, py + 5}, 0.45, draw::colour::kText,
               draw::Align::kRight);
  }
  cv::rectangle(canvas, panel, draw::colour::kFrame, 1);
  draw::text(canvas, "x [m]", {panel.x + panel.width / 2, panel.y + panel.height + 42}, 0.5, draw::colour::kText,
             draw::Align::kCentre);
  draw::text(canvas, "y [m]", {panel.x - 10, panel.y - 8}, 0.5, draw::colour::kText, draw::Align::kRight);
}

void drawScaleBar(cv::Mat& canvas, const MapView& view) {
  // Below the panel's bottom-left corner, level with the x-axis title: it never hides the map.
  const cv::Rect& panel = view.panel();
  const double length_m = draw::niceStep(view.right() - view.left(), 5);
  const int length_px = static_cast<int>(std::lround(length_m * view.pixelsPerMetre()));
  const cv::Point start(panel.x, panel.y + panel.height + 44);
  cv::rectangle(canvas, {start.x, start.y - 4}, {start.x + length_px, start.y + 4}, draw::colour::kText, cv::FILLED);
  cv::rectangle(canvas, {start.x + length_px / 2, start.y - 3}, {start.x + length_px - 1, start.y + 3},
                cv::Scalar(255, 255, 255), cv::FILLED);
  draw::text(canvas, draw::tickLabel(length_m, length_m) + " m", {start.x + length_px + 10, start.y + 6}, 0.5,
             draw::colour::kText);
}

}  // namespace mvp::eval
