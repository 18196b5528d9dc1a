#pragma once
// walls_gt.json: every planned wall face that was built, as its as-built segment (found in the as-built
// raster along the face normal), the plan face it realizes, its class, and whether the cameras saw it
// within the depth band for enough frames.
#include <nlohmann/json.hpp>
#include <vector>

#include "floorplan/floor_plan.hpp"
#include "sim/site_model.hpp"

namespace mvp::sim {

struct WallVisibility {
  // frames_seen[r]: frames in which wall run r covered at least the pixel threshold.
  std::vector<int> frames_seen;
  int min_frames = 15;
};

nlohmann::json wallsGroundTruth(const FloorPlan& planned, const FloorPlan& as_built, const SiteModel& model,
                                const WallVisibility& visibility);

}  // namespace mvp::sim
