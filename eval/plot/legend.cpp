#include "eval/plot/legend.hpp"

#include <opencv2/imgproc.hpp>

#include "eval/plot/drawing.hpp"

namespace mvp::eval {

int drawLegend(cv::Mat& canvas, cv::Point top_left, const std::vector<LegendEntry>& entries) {
  constexpr int kRow = 26;
  constexpr int kSwatch = 34;
  int y = top_left.y;
  for (const LegendEntry& entry : entries) {
    const cv::Point a(top_left.x, y + kRow / 2);
    const cv::Point b(top_left.x + kSwatch, y + kRow / 2);
    switch (entry.style) {
      case LegendEntry::Style::kLine: cv::line(canvas, a, b, entry.colour, 2, cv::LINE_AA); break;
      case LegendEntry::Style::kThickLine: cv::line(canvas, a, b, entry.colour, 4, cv::LINE_AA); break;
      case LegendEntry::Style::kDashed: draw::dashedLine(canvas, a, b, entry.colour, 2, 7.0, 5.0); break;
      case LegendEntry::Style::kMarker:
        cv::circle(canvas, (a + b) / 2, 7, entry.colour, cv::FILLED, cv::LINE_AA);
        cv::circle(canvas, (a + b) / 2, 7, draw::colour::kText, 1, cv::LINE_AA);
        break;
    }
    draw::text(canvas, entry.label, {b.x + 10, y + kRow / 2 + 5}, 0.48, draw::colour::kText);
    y += kRow;
  }
  return y;
}

}  // namespace mvp::eval
