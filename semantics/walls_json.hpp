#pragma once
// walls.json of a run (schema in docs/evaluation.md): every tracked wall with its segment, normal, state
// and observing keyframes, in the run's world frame (the plan frame once the run is anchored to the plan).
// The matched plan face comes from the plan integration's committed associations; null for the others.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/pipeline/messages.hpp"
#include "semantics/wall_tracker.hpp"

namespace mvp {

// `matches`: the plan face each matched wall (by id) was associated with.
nlohmann::json wallsJson(const std::vector<TrackedWall>& walls, const std::map<int, WallMatchMessage>& matches = {});
void writeWallsJson(const std::string& path, const std::vector<TrackedWall>& walls,
                    const std::map<int, WallMatchMessage>& matches = {});

}  // namespace mvp
