#pragma once
// The as-built site differs from the plan: some planned interior walls are not built yet and some are
// built a few centimetres off their line. Edits the plan raster; faces of the plan say where walls are.
#include <cstdint>

#include "floorplan/floor_plan.hpp"
#include "sim/scenario.hpp"

namespace mvp::sim {

struct AsBuiltEdits {
  int removed_faces = 0;
  int offset_faces = 0;
};

// `plan` holds the planned raster and faces; its raster is edited in place into the as-built one.
AsBuiltEdits applyAsBuiltDeviations(const AsBuiltParams& params, std::uint64_t seed, FloorPlan* plan);

// Thickness of the wall behind a face at its midpoint (m), searched up to `max_m`; max_m + 1 when thicker.
double wallThicknessBehind(const FloorPlan& plan, const Eigen::Vector2d& point, const Eigen::Vector2d& normal,
                           double max_m);

}  // namespace mvp::sim
