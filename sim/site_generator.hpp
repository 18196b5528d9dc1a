#pragma once
// A procedural building floor, so the repository alone can simulate a site: exterior walls with window
// bands, a column grid, a corridor with rooms on both sides (doors are not drawn, as on the Hilti
// plans), and a stair core. Written as a plan raster in the Hilti convention (8-bit PNG, walls 0, free
// 255, 0.01 m/px, origin at the bottom-left pixel) and as a DXF with exterior/interior/column layers.
#include <string>
#include <vector>

#include "sim/scenario.hpp"

namespace mvp::sim {

enum class GeneratedLayer { Exterior, Interior, Column };

// An axis-aligned solid rectangle of the plan, metres.
struct PlanRectangle {
  double x0, y0, x1, y1;
  GeneratedLayer layer;
};

struct GeneratedSite {
  std::vector<PlanRectangle> solids;
  // Window openings through the facade (not drawn on the plan, which shows windows closed as the
  // masks_with_windows plans do; the 3D site cuts them between sill and head height).
  std::vector<PlanRectangle> windows;
  double extent_x_m = 0;   // raster size (building + margin)
  double extent_y_m = 0;
};

GeneratedSite generateSite(const GeneratedSiteParams& params);

// Writes <stem>.png, <stem>.dxf and the shared sidecar <stem>.yaml (resolution, origin, DXF layer table).
// Returns the PNG path.
std::string writeGeneratedSite(const GeneratedSite& site, const std::string& dir, const std::string& stem = "floorplan");

}  // namespace mvp::sim
