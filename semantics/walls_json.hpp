#pragma once
// walls.json of a run (schema in docs/evaluation.md): every tracked wall with its segment, normal, state
// and observing keyframes, in the run's world frame (the plan frame once the run is anchored to the plan).
// The matched plan face comes from the plan integration's committed associations; null for the others.
// Each wall names its reference keyframe (the best-supported fit, which its plane comes from and which it
// moved with) and, when known, that keyframe's cam0 stamp: the evaluation places the wall by the
// ground-truth pose at that stamp to judge the detection apart from the trajectory's drift.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/pipeline/messages.hpp"
#include "semantics/wall_tracker.hpp"

namespace mvp {

// `matches`: the plan face each matched wall (by id) was associated with; `keyframe_stamps_s`: cam0 stamp
// (the trajectory's clock) by keyframe id.
nlohmann::json wallsJson(const std::vector<TrackedWall>& walls, const std::map<int, WallMatchMessage>& matches = {},
                         const std::map<std::uint64_t, double>& keyframe_stamps_s = {});
void writeWallsJson(const std::string& path, const std::vector<TrackedWall>& walls,
                    const std::map<int, WallMatchMessage>& matches = {},
                    const std::map<std::uint64_t, double>& keyframe_stamps_s = {});

}  // namespace mvp
