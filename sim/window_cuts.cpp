#include "sim/window_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace mvp::sim {

FloorPlan cutWindows(const FloorPlan& plan, const std::vector<PlanRectangle>& windows) {
  FloorPlan cut = plan;
  cut.walls = plan.walls.clone();
  const double res = plan.resolution_m;
  for (const PlanRectangle& w : windows) {
    // Pixels whose centres lie inside the rectangle (see the raster convention in floor_plan.hpp).
    const int c0 = std::max(0, static_cast<int>(std::ceil((w.x0 - plan.origin_m.x()) / res - 1e-9)));
    const int c1 = std::min(plan.cols() - 1, static_cast<int>(std::floor((w.x1 - plan.origin_m.x()) / res + 1e-9)));
    const int r0 = std::max(0, plan.rows() - 1 - static_cast<int>(std::floor((w.y1 - plan.origin_m.y()) / res + 1e-9)));
    const int r1 = std::min(plan.rows() - 1,
                            plan.rows() - 1 - static_cast<int>(std::ceil((w.y0 - plan.origin_m.y()) / res - 1e-9)));
    if (c0 > c1 || r0 > r1) continue;
    cv::rectangle(cut.walls, cv::Point(c0, r0), cv::Point(c1, r1), cv::Scalar(0), cv::FILLED);
  }
  return cut;
}

void addSillsAndLintels(const std::vector<PlanRectangle>& windows, const BuildingParams& building, SiteModel* model) {
  const double z0 = building.floor_z_m;
  const double z1 = z0 + building.ceiling_height_m;
  TriangleTag tag;
  tag.surface = Surface::Wall;
  tag.material = 1;  // cast concrete, as the facade
  for (const PlanRectangle& w : windows) {
    const double cx = 0.5 * (w.x0 + w.x1);
    const double cy = 0.5 * (w.y0 + w.y1);
    const double hx = 0.5 * (w.x1 - w.x0);
    const double hy = 0.5 * (w.y1 - w.y0);
    const double sill = z0 + building.window_sill_m;
    const double head = z0 + building.window_head_m;
    if (sill > z0) model->addBox({cx, cy, 0.5 * (z0 + sill)}, {hx, hy, 0.5 * (sill - z0)}, 0.0, tag);
    if (z1 > head) model->addBox({cx, cy, 0.5 * (head + z1)}, {hx, hy, 0.5 * (z1 - head)}, 0.0, tag);
  }
}

}  // namespace mvp::sim
