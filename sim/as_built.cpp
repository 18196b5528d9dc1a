#include "sim/as_built.hpp"

#include <random>

#include "sim/raster_drawing.hpp"

namespace mvp::sim {
namespace {

constexpr double kMaxPartitionThickness_m = 0.3;  // thicker walls are structural and always built
constexpr double kMinLength_m = 1.0;
constexpr double kMaxLength_m = 12.0;
constexpr double kEndMargin_m = 0.05;             // keep the junctions with crossing walls

}  // namespace

double wallThicknessBehind(const FloorPlan& plan, const Eigen::Vector2d& point, const Eigen::Vector2d& normal,
                           double max_m) {
  const double step = plan.resolution_m;
  bool entered = false;
  for (double d = -2 * step; d <= max_m + 2 * step; d += step) {
    const bool wall = plan.isWall(point.x() - d * normal.x(), point.y() - d * normal.y());
    if (wall) entered = true;
    if (entered && !wall) return d;
  }
  return max_m + 1.0;
}

AsBuiltEdits applyAsBuiltDeviations(const AsBuiltParams& params, std::uint64_t seed, FloorPlan* plan) {
  AsBuiltEdits edits;
  if (!plan->hasRaster()) return edits;
  std::mt19937_64 rng(seed ^ 0x5eed0a5b17ULL);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, params.offset_sigma_m);
  const FloorPlan planned = *plan;
  for (const WallFace& face : planned.faces) {
    // Draw both numbers for every face so that changing one fraction does not reshuffle the other.
    const double pick = uniform(rng);
    const double offset = normal(rng);
    if (face.wall_class != WallClass::Interior) continue;
    if (face.length() < kMinLength_m || face.length() > kMaxLength_m) continue;
    const double thickness = wallThicknessBehind(planned, face.midpoint(), face.normal, kMaxPartitionThickness_m);
    if (thickness > kMaxPartitionThickness_m) continue;
    const bool remove = pick < params.missing_interior_fraction;
    const bool shift = !remove && pick < params.missing_interior_fraction + params.offset_fraction;
    if (!remove && !shift) continue;
    const Eigen::Vector2d axis = face.direction();
    const double half_along = 0.5 * face.length() - kEndMargin_m;
    const Eigen::Vector2d centre = face.midpoint() - 0.5 * thickness * face.normal;
    fillOrientedRect(plan, centre, axis, half_along, 0.5 * thickness + plan->resolution_m, 0);
    if (shift) {
      fillOrientedRect(plan, centre + offset * face.normal, axis, half_along, 0.5 * thickness, 255);
      ++edits.offset_faces;
    } else {
      ++edits.removed_faces;
    }
  }
  return edits;
}

}  // namespace mvp::sim
