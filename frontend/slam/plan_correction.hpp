#pragma once
// The write-back of the plan integration (paper Sec. III-D, end of Step 2) into one map: every keyframe
// from the first one listed moves by its correction (plan_correction_deltas.hpp), velocities rotate
// with their keyframes, and each map point moves rigidly with its most recent observer that moved. The
// IMU preintegrations need nothing: they depend on the biases only, and the inertial factors re-evaluate
// them at the new states. The targets become the keyframes' persistent plan priors (Step 3): a keyframe
// corrected again keeps the normals of its earlier walls that the new ones do not repeat.
//
// The caller holds the map's unique lock.
#include <optional>

#include "core/pipeline/messages.hpp"
#include "frontend/map/map.hpp"

namespace mvp {

struct PlanCorrectionSummary {
  std::size_t keyframes_moved = 0;
  std::size_t points_moved = 0;
  std::size_t priors_set = 0;
  // The correction of the newest keyframe, for state kept outside the map (the last tracked frames).
  std::optional<SE3> newest_delta;
};

PlanCorrectionSummary applyPlanCorrection(Map& map, const PlanCorrectionMessage& correction);

}  // namespace mvp
