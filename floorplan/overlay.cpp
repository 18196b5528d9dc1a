#include "floorplan/overlay.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace mvp {
namespace {

cv::Scalar classColour(WallClass wall_class) {
  switch (wall_class) {
    case WallClass::Exterior: return {0, 0, 220};
    case WallClass::Interior: return {220, 80, 0};
    case WallClass::Column: return {0, 170, 0};
  }
  return {0, 0, 0};
}

// A canvas frame for faces without a raster: 2 cm/px with a 1 m margin.
FloorPlan canvasAround(const std::vector<WallFace>& faces) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e18), hi = Eigen::Vector2d::Constant(-1e18);
  for (const auto& f : faces) {
    lo = lo.cwiseMin(f.p0).cwiseMin(f.p1);
    hi = hi.cwiseMax(f.p0).cwiseMax(f.p1);
  }
  if (faces.empty()) lo = hi = Eigen::Vector2d::Zero();
  FloorPlan canvas;
  canvas.resolution_m = 0.02;
  canvas.origin_m = lo - Eigen::Vector2d::Constant(1.0);
  const Eigen::Vector2d size = (hi - lo) / canvas.resolution_m + Eigen::Vector2d::Constant(2.0 / canvas.resolution_m);
  const int cols = std::clamp(static_cast<int>(size.x()) + 1, 1, 20000);
  const int rows = std::clamp(static_cast<int>(size.y()) + 1, 1, 20000);
  canvas.walls = cv::Mat(rows, cols, CV_8UC1, cv::Scalar(0));
  return canvas;
}

}  // namespace

cv::Mat drawFaceOverlay(const FloorPlan& plan, const std::vector<WallFace>& faces, const OverlayOptions& options) {
  const FloorPlan frame = plan.hasRaster() ? plan : canvasAround(faces);
  cv::Mat gray(frame.walls.size(), CV_8UC1, cv::Scalar(255));
  gray.setTo(175, frame.walls);  // walls light enough for the coloured faces to stand out
  cv::Mat image;
  cv::cvtColor(gray, image, cv::COLOR_GRAY2BGR);
  auto px = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d q = frame.planToPixel(p);
    return cv::Point(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
  };
  for (const auto& face : faces) {
    const cv::Scalar colour = classColour(face.wall_class);
    cv::line(image, px(face.p0), px(face.p1), colour, options.line_width_px, cv::LINE_AA);
    const Eigen::Vector2d mid = face.midpoint();
    cv::line(image, px(mid), px(mid + options.normal_tick_m * face.normal), colour,
             std::max(1, options.line_width_px - 1), cv::LINE_AA);
  }
  return image;
}

void writeFaceOverlay(const std::string& png_path, const FloorPlan& plan, const std::vector<WallFace>& faces,
                      const OverlayOptions& options) {
  const cv::Mat image = drawFaceOverlay(plan, faces, options);
  bool ok = false;
  try {
    ok = cv::imwrite(png_path, image);
  } catch (const cv::Exception& e) {
    throw Error(png_path, "", std::string("cannot write the overlay: ") + e.what());
  }
  if (!ok) throw Error(png_path, "", "cannot write the overlay image");
}

}  // namespace mvp
