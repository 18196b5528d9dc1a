#pragma once
// Exterior / interior / column labels of faces from the wall raster alone. The building footprint is the
// wall raster closed over door-sized gaps; free space connected to the image border outside it is
// "outside". A face is exterior when either side of its wall is outside (the facade's outer face, or the
// inner face of a wall whose other side is outside), column when its wall is a small isolated blob.
#include <opencv2/core.hpp>

#include "floorplan/floor_plan.hpp"

namespace mvp {

struct WallClassOptions {
  double footprint_resolution_m = 0.05;  // coarse grid of the footprint and blob analysis
  double closing_m = 3.0;                // gaps narrower than this (doors, facade openings) are closed
  double column_max_size_m = 1.2;        // isolated blobs no larger than this are columns
  double max_wall_thickness_m = 1.0;     // how far to look through a wall for its other side
};

class WallClassifier {
 public:
  WallClassifier(const FloorPlan& plan, const WallClassOptions& options = {});
  WallClass classify(const WallFace& face) const;
  // True when the plan point lies in free space outside the building.
  bool isOutside(const Eigen::Vector2d& p) const;

 private:
  bool isColumnAt(const Eigen::Vector2d& p) const;
  std::optional<cv::Point> coarseCell(const Eigen::Vector2d& p) const;

  const FloorPlan& plan_;
  WallClassOptions options_;
  double factor_ = 1.0;    // fine pixels per coarse cell
  cv::Mat outside_;        // coarse, 255 = outside the building
  cv::Mat column_;         // coarse, 255 = cell of a column blob
};

// Sets the class of every face of `plan` with WallClassifier.
void classifyFaces(FloorPlan& plan, const WallClassOptions& options = {});

}  // namespace mvp
