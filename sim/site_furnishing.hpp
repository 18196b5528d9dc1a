#pragma once
// What a site has besides walls: strip lights and pipes under the ceiling, lintels over cut doors, and
// clutter on the floor (material stacks and boxes, clusters of shoring props, scaffold frames in front of
// walls), kept clear of the camera path so the replayed motion never passes through an object.
#include <cstdint>
#include <vector>

#include "floorplan/floor_plan.hpp"
#include "sim/door_cuts.hpp"
#include "sim/scenario.hpp"
#include "sim/site_model.hpp"

namespace mvp::sim {

struct FurnishingCounts {
  int lamps = 0, pipes = 0, clutter = 0, props = 0, scaffolds = 0;
};

FurnishingCounts furnishSite(const FloorPlan& as_built, const std::vector<Eigen::Vector2d>& camera_path,
                             const std::vector<DoorCut>& doors, const BuildingParams& building,
                             const AsBuiltParams& params, std::uint64_t seed, SiteModel* model);

}  // namespace mvp::sim
