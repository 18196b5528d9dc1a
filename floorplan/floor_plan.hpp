#pragma once
// A loaded floor plan: its canonical wall faces and the wall occupancy raster they came from (or were
// drawn into, for a CAD plan), with the metric transform between raster pixels and plan metres.
//
// Raster convention (ARCHITECTURE.md): row 0 of `walls` is the TOP row of the image, as in the PNG; the
// plan frame has +x right, +y up, and `origin_m` is the plan position of the CENTRE of the bottom-left
// pixel (column 0, row rows-1). So pixel (col, row) has its centre at
//   x = origin_m.x + col * resolution_m,   y = origin_m.y + (rows - 1 - row) * resolution_m.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "floorplan/georeference.hpp"
#include "floorplan/wall_face.hpp"

namespace mvp {

struct FloorPlan {
  std::string source;                 // file it was loaded from
  std::vector<WallFace> faces;        // canonical faces, plan frame
  cv::Mat walls;                      // CV_8UC1, 255 = wall/column, 0 = free; empty if no raster
  double resolution_m = 0.01;         // metres per pixel
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // plan position of the bottom-left pixel centre
  std::optional<Georeference> georeference;

  bool hasRaster() const { return !walls.empty(); }
  int cols() const { return walls.cols; }
  int rows() const { return walls.rows; }

  // Centre of pixel (col, row) in plan metres (row 0 = top image row). Fractional pixels are allowed.
  Eigen::Vector2d pixelToPlan(double col, double row) const;
  // Continuous pixel coordinates (col, row) of a plan point; round to get the pixel containing it.
  Eigen::Vector2d planToPixel(const Eigen::Vector2d& p_plan) const;
  // The pixel containing the plan point, when inside the raster.
  std::optional<cv::Point> pixelAt(const Eigen::Vector2d& p_plan) const;
  // True when (x, y) in plan metres falls on a wall pixel; false outside the raster or without one.
  bool isWall(double x, double y) const;
  // Plan extent of the raster: [min, max] corners of the covered area (pixel edges, not centres).
  Eigen::Vector2d rasterMin() const;
  Eigen::Vector2d rasterMax() const;
};

}  // namespace mvp
