#include "eval/plot/error_panel.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "eval/plot/drawing.hpp"

namespace mvp::eval {

void drawErrorPanel(cv::Mat& canvas, const cv::Rect& panel, const ErrorSeries& series) {
  const double t_end = std::max({series.t_end_s, series.t.empty() ? 0.0 : series.t.back(), 1e-3});
  double v_max = 0.0;
  for (double v : series.value) v_max = std::max(v_max, v);
  const double v_step = draw::niceStep(v_max > 0.0 ? v_max : 1.0, 4);
  const double v_top = std::max(v_step, std::ceil(v_max * 1.05 / v_step) * v_step);
  const auto px = [&](double t) { return panel.x + static_cast<int>(std::lround(t / t_end * panel.width)); };
  const auto py = [&](double v) {
    return panel.y + panel.height - static_cast<int>(std::lround(v / v_top * panel.height));
  };

  cv::rectangle(canvas, panel, cv::Scalar(255, 255, 255), cv::FILLED);
  if (series.skipped_until_s > 0.0) {
    const cv::Rect skipped(panel.x, panel.y, std::max(1, px(std::min(series.skipped_until_s, t_end)) - panel.x),
                           panel.height);
    cv::rectangle(canvas, skipped, draw::colour::kSkipped, cv::FILLED);
    draw::text(canvas, "skipped", {skipped.x + 4, panel.y + 16}, 0.4, draw::colour::kFrame);
  }
  for (double v = 0.0; v <= v_top + 1e-9; v += v_step) {
    cv::line(canvas, {panel.x, py(v)}, {panel.x + panel.width, py(v)}, draw::colour::kGrid, 1);
    draw::text(canvas, draw::tickLabel(v, v_step), {panel.x - 8, py(v) + 5}, 0.42, draw::colour::kText,
               draw::Align::kRight);
  }
  const double t_step = draw::niceStep(t_end, 10);
  for (double t = 0.0; t <= t_end + 1e-9; t += t_step) {
    cv::line(canvas, {px(t), panel.y + panel.height}, {px(t), panel.y + panel.height + 5}, draw::colour::kFrame, 1);
    draw::text(canvas, draw::tickLabel(t, t_step), {px(t), panel.y + panel.height + 20}, 0.42, draw::colour::kText,
               draw::Align::kCentre);
  }
  std::vector<cv::Point> points;
  for (std::size_t i = 0; i < series.t.size() && i < series.value.size(); ++i) {
    points.emplace_back(px(series.t[i]), py(series.value[i]));
  }
  draw::polyline(canvas, points, series.colour, 2);
  cv::rectangle(canvas, panel, draw::colour::kFrame, 1);
  draw::text(canvas, series.title, {panel.x, panel.y - 8}, 0.5, draw::colour::kText);
}

}  // namespace mvp::eval
