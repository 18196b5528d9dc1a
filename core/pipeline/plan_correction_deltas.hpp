#pragma once
// How a plan_correction moves each keyframe, for every module that keeps keyframe-bound state (the
// SLAM's map, the wall tracker, the plan integration's own copy of the poses): keyframe k >= the first
// listed one moves by after * before^-1 of the latest listed keyframe <= k; older keyframes do not move.
#include <cstdint>
#include <map>
#include <vector>

#include "core/pipeline/messages.hpp"

namespace mvp {

// `keyframes`: the ids to move, in any order. Returns the world-to-world motion of each that moves.
std::map<std::uint64_t, SE3> keyframeDeltas(const PlanCorrectionMessage& correction,
                                            const std::vector<std::uint64_t>& keyframes);

// The motion `motions` lists for the latest id <= `id`; nullptr when `id` is older than every listed id.
const SE3* latestMotionAtOrBefore(const std::map<std::uint64_t, SE3>& motions, std::uint64_t id);

}  // namespace mvp
