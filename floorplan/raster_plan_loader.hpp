#pragma once
// Loads a raster floor plan (8-bit PNG, walls 0 / free 255, by default 0.01 m/px with the origin at the
// bottom-left pixel) into a FloorPlan: wall occupancy raster plus canonical wall faces from contour
// extraction and line fitting. A sidecar YAML beside the image (same name, .yaml) may override the
// resolution and origin and add a georeference (see plan_sidecar.hpp). Every failure is an mvp::Error.
#include <opencv2/core.hpp>
#include <string>

#include "floorplan/floor_plan.hpp"

namespace mvp {

struct RasterFaceOptions {
  double min_face_length_m = 0.30;   // shorter straight runs are not faces a camera can detect
  double line_tolerance_m = 0.025;   // max deviation of the boundary from a fitted face
  int wall_threshold = 128;          // gray < threshold is wall
};

// Loads `png_path` and its sidecar `<stem>.yaml` when present.
FloorPlan loadRasterPlan(const std::string& png_path, const RasterFaceOptions& options = {});

// Builds a plan from an in-memory gray image (walls dark) with the given metric transform; `source`
// names it in errors. Used by the loader, the simulator and tests.
FloorPlan rasterPlanFromImage(const cv::Mat& gray, double resolution_m, const Eigen::Vector2d& origin_m,
                              const std::string& source, const RasterFaceOptions& options = {});

}  // namespace mvp
