#pragma once
// Detected walls judged apart from the trajectory's drift. A wall in walls.json is where the estimate puts
// it: its plane as the reference keyframe fitted it, carried by that keyframe's final pose. Drift of that
// pose between passes (0.3-0.5 m on the longer replays) then moves a correctly detected wall off its
// physical wall, and plan-frame scoring calls it false. The paper's protocol asks whether a detection is
// on the same physical wall; so each wall is moved by the yaw and translation that take the estimated cam0
// pose at its reference stamp onto the ground-truth pose there, i.e. placed as its keyframe saw it.
#include <cstddef>
#include <vector>

#include "core/io/tum.hpp"
#include "eval/wall_file.hpp"

namespace mvp::eval {

struct PlacedWalls {
  std::vector<Wall> walls;  // in file order; a wall that cannot be placed is kept where the file has it
  std::size_t placed = 0;
  std::size_t not_placed = 0;  // no reference stamp, or no estimated or reference pose within max_dt_s of it
};

// `reference` and `estimate`: cam0 poses sorted by time (groundtruth.tum and trajectory.tum).
PlacedWalls placeAtReferenceKeyframes(const std::vector<Wall>& detected, const std::vector<StampedPose>& reference,
                                      const std::vector<StampedPose>& estimate, double max_dt_s);

}  // namespace mvp::eval
