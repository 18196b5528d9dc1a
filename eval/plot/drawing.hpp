#pragma once
// Small drawing helpers over OpenCV for the plots: anti-aliased text with alignment, "nice" tick steps,
// dashed lines, and the palette shared by every panel so the legend and the drawing agree.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace mvp::eval::draw {

// BGR colours.
namespace colour {
const cv::Scalar kGroundTruth(40, 150, 20);     // green
const cv::Scalar kEstimate(30, 60, 220);        // red
const cv::Scalar kInitialPose(0, 170, 250);     // amber
const cv::Scalar kWallCorrect(200, 110, 0);     // blue
const cv::Scalar kWallWrong(180, 0, 200);       // magenta
const cv::Scalar kWallUnmatched(0, 140, 255);   // orange
const cv::Scalar kWallFalse(20, 20, 160);       // dark red
const cv::Scalar kWallOther(150, 150, 150);     // duplicates, ignored
const cv::Scalar kWallTentative(190, 190, 190);
const cv::Scalar kWallMissed(210, 160, 200);    // reference walls nobody detected
const cv::Scalar kText(30, 30, 30);
const cv::Scalar kGrid(225, 215, 205);
const cv::Scalar kFrame(90, 90, 90);
const cv::Scalar kSkipped(235, 235, 235);
}  // namespace colour

enum class Align { kLeft, kCentre, kRight };

constexpr int kFont = 0;  // cv::FONT_HERSHEY_SIMPLEX

// Draws `text` with its baseline at anchor.y, aligned horizontally on anchor.x.
void text(cv::Mat& image, const std::string& text, cv::Point anchor, double scale, const cv::Scalar& colour,
          Align align = Align::kLeft, int thickness = 1);
cv::Size textSize(const std::string& text, double scale, int thickness = 1);

// 1, 2 or 5 times a power of ten, giving about `ticks` intervals over `range`.
double niceStep(double range, int ticks);
// A tick value without trailing zeros ("2.5", "10").
std::string tickLabel(double value, double step);

void dashedLine(cv::Mat& image, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour, int thickness,
                double dash_px = 8.0, double gap_px = 6.0);
void polyline(cv::Mat& image, const std::vector<cv::Point>& points, const cv::Scalar& colour, int thickness);

}  // namespace mvp::eval::draw
