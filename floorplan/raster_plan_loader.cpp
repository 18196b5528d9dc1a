#include "floorplan/raster_plan_loader.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "floorplan/canonicalize.hpp"
#include "floorplan/plan_sidecar.hpp"
#include "floorplan/raster_face_extraction.hpp"
#include "floorplan/wall_classifier.hpp"

namespace mvp {
namespace {

cv::Mat toGray8(const cv::Mat& image, const std::string& source) {
  if (image.depth() != CV_8U) {
    throw Error(source, "", "expected an 8-bit image (walls 0, free 255), got a deeper pixel format");
  }
  cv::Mat gray;
  switch (image.channels()) {
    case 1: gray = image; break;
    case 3: cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY); break;
    case 4: cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY); break;
    default: throw Error(source, "", "unsupported channel count " + std::to_string(image.channels()));
  }
  return gray;
}

}  // namespace

FloorPlan rasterPlanFromImage(const cv::Mat& gray_in, double resolution_m, const Eigen::Vector2d& origin_m,
                              const std::string& source, const RasterFaceOptions& options) {
  if (gray_in.empty()) throw Error(source, "", "empty image");
  if (!(resolution_m > 0.0)) throw Error(source, "resolution", "resolution must be positive");
  const cv::Mat gray = toGray8(gray_in, source);
  FloorPlan plan;
  plan.source = source;
  plan.resolution_m = resolution_m;
  plan.origin_m = origin_m;
  cv::threshold(gray, plan.walls, options.wall_threshold - 1, 255, cv::THRESH_BINARY_INV);  // dark = wall
  const double wall_fraction = cv::countNonZero(plan.walls) / static_cast<double>(plan.walls.total());
  if (wall_fraction == 0.0) throw Error(source, "", "no wall pixels (walls must be black, value < " +
                                                        std::to_string(options.wall_threshold) + ")");
  if (wall_fraction > 0.98) {
    throw Error(source, "", "almost no free space (" + std::to_string(static_cast<int>(wall_fraction * 100)) +
                                "% wall pixels): is the image inverted? walls must be 0, free space 255");
  }
  plan.faces = extractRasterFaces(plan, options);
  classifyFaces(plan);
  CanonicalizeOptions canonical;
  canonical.min_face_length_m = options.min_face_length_m;
  plan.faces = canonicalizeFaces(std::move(plan.faces), canonical);
  if (plan.faces.empty()) throw Error(source, "", "no straight wall face of at least " +
                                                      std::to_string(options.min_face_length_m) + " m found");
  return plan;
}

FloorPlan loadRasterPlan(const std::string& png_path, const RasterFaceOptions& options) {
  if (!std::filesystem::is_regular_file(png_path)) throw Error(png_path, "", "no such file");
  const PlanSidecar sidecar = loadSidecarFor(png_path);
  const cv::Mat image = cv::imread(png_path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw Error(png_path, "", "not a readable image (expected an 8-bit PNG)");
  FloorPlan plan = rasterPlanFromImage(image, sidecar.resolution_m.value_or(0.01),
                                       sidecar.origin_m.value_or(Eigen::Vector2d::Zero()), png_path, options);
  plan.georeference = sidecar.georeference;
  return plan;
}

}  // namespace mvp
