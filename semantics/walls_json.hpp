#pragma once
// walls.json of a run (schema in docs/evaluation.md): every tracked wall with its segment, normal, state
// and observing keyframes, in the run's world frame (the plan frame once the run is anchored to the plan).
// The matched plan face is filled in by the association; until then it is null.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "semantics/wall_tracker.hpp"

namespace mvp {

nlohmann::json wallsJson(const std::vector<TrackedWall>& walls);
void writeWallsJson(const std::string& path, const std::vector<TrackedWall>& walls);

}  // namespace mvp
