#pragma once
// A time-series panel: one error curve over time with labelled axes, the skipped head of the run shaded.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace mvp::eval {

struct ErrorSeries {
  std::string title;               // drawn above the panel
  std::vector<double> t;           // seconds since the first reference pose
  std::vector<double> value;       // metres
  cv::Scalar colour;
  double skipped_until_s = 0.0;    // shaded [0, skipped_until_s): not evaluated
  double t_end_s = 0.0;            // right end of the time axis
};

void drawErrorPanel(cv::Mat& canvas, const cv::Rect& panel, const ErrorSeries& series);

}  // namespace mvp::eval
