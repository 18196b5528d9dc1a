#pragma once
// Step 1 of the plan integration (paper Sec. III-D): the local 4-DoF alignment mini-graph of one
// committed association (W_s, W_plan). The plan face is a fixed vertex, the detected wall an optimizable
// one, joined by a high-information plane_alignment edge; every keyframe that observed W_s is tied to it
// by a plane_projection edge against the measurement it stored when it observed the wall, and the
// window's keyframes to each other by relative_4dof edges (temporal chain and covisibility) that keep
// the local shape. Free keyframes: the observers, the temporal gap between them and their covisibility
// neighbours, capped at the most recent `max_window`. The window's oldest keyframe is held along the
// wall and vertically (one wall fixes just yaw and the across-wall position), and across it and in yaw
// as firmly as the last placed keyframe before it (an earlier correction, else the plan anchor with its
// own uncertainty) and the relative edges from there would hold it: the drift the chain between them
// allows; across the wall, only a correction by a parallel wall counts as placing a keyframe. An exact
// anchor in the window before any correction is the gauge, fixed. The result is corrected keyframe
// targets with the wall's normal, not pose edits: Step 2 propagates them.
#include <set>
#include <utility>
#include <vector>

#include "backend/relative_edge_sigmas.hpp"
#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"
#include "core/variables/vertical_plane.hpp"

namespace mvp {

struct MiniGraphParams {
  // Lambda_B, the alignment edge. The paper's is "high information"; ours states what the two planes
  // can agree to: across the wall the face's as-built tolerance (MiniGraphProblem::plan_tolerance_m), in
  // angle the detected wall's own accuracy, its ends' error over its length (not below the floor). A
  // 1.9 m wall fitted 1.5 deg off turned a 30 s demo's whole trajectory by that much.
  double alignment_sigma_angle = 1e-3;     // rad, floor
  double wall_end_sigma_m = 0.02;          // each end of the detected segment
  // Lambda_pi: a keyframe's wall measurement, about the wall fit's accuracy.
  double projection_sigma_angle = 0.01;    // rad
  double projection_sigma_distance = 0.02; // m
  // Lambda_ij: relative edges, the SLAM estimate's local accuracy, growing with the motion.
  RelativeEdgeSigmas relative;
  std::size_t max_window = 200;            // the paper's maximum window size (keyframes)
  // The relative sigmas state a drift model. When the wall's offset or turn from its face is more than
  // this many sigmas of what the model and the plan tolerance predict, the model was too confident: its
  // sigmas are scaled up until the offset is that many sigmas (an adaptive, covariance-matching step).
  double drift_inflation_sigmas = 3.0;
  // An earlier correction places a keyframe across this wall when one of its walls' normals is this
  // parallel (|n_a . n_b|) to the face's: the propagation's parallel_dot (not a mini_graph key).
  double parallel_dot = 0.9;

  static MiniGraphParams fromConfig(const ConfigNode& node);
};

struct WallObservationOf {
  std::size_t keyframe = 0;            // index into the problem's poses
  Eigen::Vector3d normal_body = Eigen::Vector3d::UnitX();
  double distance_body = 0.0;          // n_b . p_b = d_b in the keyframe's body frame
};

// A keyframe an earlier correction placed, with the normals of the walls that placed it: it is known
// across those walls and in yaw, not along them.
struct PlacedKeyframe {
  std::size_t keyframe = 0;            // index into the problem's poses
  std::vector<Eigen::Vector3d> wall_normals;
};

struct MiniGraphProblem {
  std::vector<SE3> poses;              // T_world_imu of the map's keyframes, in time order
  std::vector<WallObservationOf> observations;
  VerticalPlane detected;              // W_s as the map has it (world)
  VerticalPlane plan;                  // W_plan, the matched face (world = plan frame)
  double detected_length_m = 1.0;      // W_s's extent
  Eigen::Vector3d detected_centre = Eigen::Vector3d::Zero();  // the middle of W_s's segment
  double plan_tolerance_m = 1e-3;      // how far W_plan may be built off its planned line
  std::vector<std::pair<std::size_t, std::size_t>> covisibility;  // keyframe pairs sharing map points
  bool earlier_correction = false;     // a previous association already anchored the map to the plan
  // How far the plan anchor (the initial pose: the map's first keyframe) may be off, until a correction
  // places that keyframe: the chain from it starts this uncertain. 0 = exact (the first keyframe is fixed).
  double initial_sigma_m = 0.0;
  double initial_sigma_yaw_rad = 0.0;
  std::vector<PlacedKeyframe> corrected;  // keyframes an earlier correction placed (any order)
  std::set<std::size_t> seams;         // first keyframes after a map merge
};

struct CorrectedTarget {
  std::size_t keyframe = 0;
  SE3 target;                          // the corrected pose (roll and pitch kept)
  Eigen::Vector3d wall_normal = Eigen::Vector3d::UnitX();  // of the plan face, world
};

struct MiniGraphResult {
  std::vector<CorrectedTarget> targets;  // one per free keyframe
  RelativeEdgeSigmas relative;           // the drift model the graph used, scaled up if the wall asked
  VerticalPlane detected;                // W_s after the alignment
  double initial_cost = 0.0, final_cost = 0.0;
};

// Throws mvp::Error when there is no observation or an index is out of range.
MiniGraphResult alignToPlan(const MiniGraphProblem& problem, const MiniGraphParams& params);

}  // namespace mvp
