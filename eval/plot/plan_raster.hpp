#pragma once
// The floor-plan raster as the plot's background: an 8-bit grey PNG (walls 0, free 255), 0.01 m/pixel,
// origin at the bottom-left pixel, +x right, +y up (the Hilti convention). A sidecar YAML beside it
// (floorplan.yaml) may override `resolution` (m/pixel) and `origin` ([x, y] of the bottom-left pixel, m);
// its other keys (the DXF layer table, ...) are not the plot's business.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

namespace mvp::eval {

struct PlanRaster {
  cv::Mat image;  // CV_8UC1, row 0 at the top
  double resolution_m = 0.01;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();

  double widthMetres() const { return image.cols * resolution_m; }
  double heightMetres() const { return image.rows * resolution_m; }
};

// Throws mvp::Error naming the file when the PNG cannot be decoded or the YAML is malformed.
// `yaml_path` may be empty or name a missing file (then the defaults hold).
PlanRaster loadPlanRaster(const std::string& png_path, const std::string& yaml_path);

}  // namespace mvp::eval
