#pragma once
// The legend: a column of entries, each a swatch (line, dashed line or marker) and its label.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace mvp::eval {

struct LegendEntry {
  enum class Style { kLine, kThickLine, kDashed, kMarker };
  std::string label;
  cv::Scalar colour;
  Style style = Style::kLine;
};

// Draws from `top_left` downwards; returns the y just below the last entry.
int drawLegend(cv::Mat& canvas, cv::Point top_left, const std::vector<LegendEntry>& entries);

}  // namespace mvp::eval
