#pragma once
// Step 2 of the plan integration (paper Sec. III-D): the targets of a Step 1 mini-graph, applied alone,
// would end at its window's boundary. A second 4-DoF pose graph propagates them: relative_4dof edges
// (temporal chain and covisibility) and unary anisotropic plan_prior factors (Lambda_t = tau I +
// s sum n n^T, lambda_r; the paper's propagation values) for the fresh targets and for every previous
// correction inside its window. The window runs from an anchor to the newest keyframe: the anchor is the
// latest previous correction whose wall normal is parallel to the fresh one, and the window extends back
// from it until it holds enough same-axis previous priors (or reaches the map's start), so the old
// correction supports the update over several keyframes rather than one. The keyframe before the window
// is held fixed, so the trajectory stays continuous there; when the window reaches the map's first
// keyframe and no correction exists yet, that keyframe (the plan anchor) is the gauge.
#include <utility>
#include <vector>

#include "backend/plan_mini_graph.hpp"
#include "core/config/config.hpp"
#include "factors/plan_prior_factor.hpp"

namespace mvp {

struct StoredCorrection {
  std::size_t keyframe = 0;
  SE3 target;
  std::vector<Eigen::Vector3d> wall_normals;
};

struct PropagationParams {
  std::size_t backward_keyframes = 20;  // the window starts this far before the anchor (or the fresh span)
  int min_same_axis_priors = 3;         // extend further back until this many same-axis priors are inside
  double parallel_dot = 0.9;            // |n_i . n_j| for "same axis", the association's value
  double relative_sigma_yaw = 0.005;    // rad
  double relative_sigma_translation = 0.02;  // m
  PlanPriorWeights prior = PlanPriorWeights::propagation();

  // Keys as the fields; prior {s, tau, lambda_r}.
  static PropagationParams fromConfig(const ConfigNode& node);
};

struct PropagationProblem {
  std::vector<SE3> poses;  // T_world_imu of the map's keyframes, in time order
  std::vector<std::pair<std::size_t, std::size_t>> covisibility;
  std::vector<CorrectedTarget> fresh;         // Step 1's targets
  std::vector<StoredCorrection> previous;     // earlier corrections still stored
};

struct PropagationResult {
  std::size_t window_begin = 0;               // first keyframe moved; the window runs to the newest
  std::vector<SE3> poses;                     // every keyframe; unchanged before window_begin
  int same_axis_priors = 0;                   // previous same-axis priors inside the window
};

// Throws mvp::Error on an empty fresh set or an index out of range.
PropagationResult propagateCorrection(const PropagationProblem& problem, const PropagationParams& params);

}  // namespace mvp
