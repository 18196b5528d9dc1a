#pragma once
// A picture of faces over a plan raster for visual checks: raster in light gray, faces coloured by class
// (exterior red, interior blue, column green) with a short tick along each normal.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "floorplan/floor_plan.hpp"

namespace mvp {

struct OverlayOptions {
  double normal_tick_m = 0.15;
  int line_width_px = 3;
};

// Draws on `plan`'s raster (or, without one, on a white canvas at 2 cm/px around the faces).
cv::Mat drawFaceOverlay(const FloorPlan& plan, const std::vector<WallFace>& faces, const OverlayOptions& options = {});
// Draws and writes a PNG; Error when it cannot be written.
void writeFaceOverlay(const std::string& png_path, const FloorPlan& plan, const std::vector<WallFace>& faces,
                      const OverlayOptions& options = {});

}  // namespace mvp
