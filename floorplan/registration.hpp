#pragma once
// Registration of CAD faces to a plan raster (paper Sec. III-C): a coarse-to-fine grid search over
// translation and a small rotation that maximizes how many samples taken just inside the CAD walls fall on
// raster wall pixels. The transform is p_plan = pivot + R(dyaw) (p_cad - pivot) + (dx, dy), pivot = the
// centre of the CAD faces' bounding box, so with dyaw = 0 (dx, dy) is the plain CAD-to-plan offset.
#include <Eigen/Core>
#include <vector>

#include "floorplan/floor_plan.hpp"

namespace mvp {

struct RegistrationOptions {
  double max_rotation_deg = 1.0;    // searched symmetrically around 0
  double sample_spacing_m = 0.05;   // along the CAD faces
  std::size_t max_coarse_samples = 4000;  // the widest levels use a stride subset
};

struct PlanRegistration {
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  Eigen::Vector2d pivot_m = Eigen::Vector2d::Zero();
  double overlap = 0.0;  // fraction of CAD samples on raster wall pixels at the solution

  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
  Eigen::Vector2d rotate(const Eigen::Vector2d& v) const;
  WallFace apply(const WallFace& face) const;
  std::vector<WallFace> apply(const std::vector<WallFace>& faces) const;
};

// Error when there are no faces or the raster has no walls.
PlanRegistration registerToRaster(const std::vector<WallFace>& cad_faces, const FloorPlan& raster,
                                  const RegistrationOptions& options = {});

}  // namespace mvp
