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
// keyframe and no correction exists yet, that keyframe (the plan anchor) is the gauge, unless the initial
// pose is known to be off (initial_sigma_*): then a first correction on an axis spreads over the whole
// chain from the start, whose keyframe is held at the anchor only as firmly as that pose is known.
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "backend/plan_mini_graph.hpp"
#include "backend/relative_edge_sigmas.hpp"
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
  // Earlier priors' normals within this angle of the fresh wall's are taken along it. Plan faces of one
  // building axis are drawn up to a degree apart; two stiff directions that far apart leave the window
  // held along the wall only by their tilt, so a disagreement across the walls slid a whole floor_4
  // map 4.2 m along them (0.75 deg, 57 fresh and 32 earlier priors).
  double axis_snap_deg = 5.0;
  RelativeEdgeSigmas relative;          // as Step 1's
  PlanPriorWeights prior = PlanPriorWeights::propagation();
  // Once corrections exist, the map's first keyframe is no longer fixed when the window reaches it: it is
  // held where the plan anchor (the initial pose) put it, this firmly, so a wall far away cannot turn the
  // start of the trajectory; an initial pose known to be off is given larger sigmas.
  double anchor_sigma_m = 0.05;
  double anchor_sigma_yaw_rad = 0.01;
  // How far the initial pose (init_pose.tum) may be off; 0 = exact, as the Localization task gives it.
  // Set by the plan module's initial_pose_sigma.
  double initial_sigma_m = 0.0;
  double initial_sigma_yaw_rad = 0.0;
  bool initialPoseUncertain() const { return initial_sigma_m > 0.0 || initial_sigma_yaw_rad > 0.0; }

  // Keys as the fields; prior {s, tau, lambda_r}.
  static PropagationParams fromConfig(const ConfigNode& node);
};

struct PropagationProblem {
  std::vector<SE3> poses;  // T_world_imu of the map's keyframes, in time order
  std::vector<std::pair<std::size_t, std::size_t>> covisibility;
  std::vector<CorrectedTarget> fresh;         // Step 1's targets
  std::vector<StoredCorrection> previous;     // earlier corrections still stored
  std::optional<RelativeEdgeSigmas> relative; // Step 1's drift model; params.relative when unset
  std::optional<SE3> anchor;                  // the first keyframe's pose at the plan anchor
  std::set<std::size_t> seams;                // first keyframes after a map merge
};

struct PropagationResult {
  std::size_t window_begin = 0;               // first keyframe moved; the window runs to the newest
  std::vector<SE3> poses;                     // every keyframe; unchanged before window_begin
  int same_axis_priors = 0;                   // previous same-axis priors inside the window
};

// Throws mvp::Error on an empty fresh set or an index out of range.
PropagationResult propagateCorrection(const PropagationProblem& problem, const PropagationParams& params);

}  // namespace mvp
