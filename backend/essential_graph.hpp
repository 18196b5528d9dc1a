#pragma once
// The 4-DoF essential-graph optimization (ORB-SLAM3's loop correction, on our factors): keyframe poses
// moved only in yaw and translation (roll and pitch are fixed by gravity), tied by relative_4dof edges
// (spanning tree, strong covisibility and loop edges), held at gauge keyframes, and, where the plan
// integration has corrected keyframes, pulled to their plan targets by plan_prior factors (the paper
// adds them here for keyframes matched to exterior walls). One call builds, solves and returns the poses.
#include <vector>

#include "backend/optimizer_options.hpp"
#include "core/geometry/pose4dof.hpp"

namespace mvp {

struct PoseGraphEdge {
  std::size_t i = 0, j = 0;
  Pose4Dof relative;  // pose j in i's yaw frame (Relative4DofFactor::relativeOf for edges kept as they are)
  double sigma_yaw = 0.01;
  double sigma_translation = 0.05;
};

struct PlanTarget {
  std::size_t keyframe = 0;
  SE3 target;                              // the corrected pose stored by the plan integration
  std::vector<Eigen::Vector3d> wall_normals;  // of the walls it was corrected against
};

struct EssentialGraphProblem {
  std::vector<SE3> poses;                // T_world_imu of every keyframe, before the correction
  std::vector<PoseGraphEdge> edges;
  std::vector<std::size_t> fixed;        // gauge keyframes; at least one unless plan targets hold the graph
  std::vector<PlanTarget> plan_targets;
};

struct EssentialGraphResult {
  std::vector<SE3> poses;  // corrected; each keeps its roll and pitch
  double initial_cost = 0.0, final_cost = 0.0;
  bool converged = false;
};

// Throws mvp::Error on an edge or target naming a keyframe that does not exist, or a graph with no gauge.
EssentialGraphResult optimizeEssentialGraph(const EssentialGraphProblem& problem, const OptimizerOptions& options);

// Options suited to it: sparse normal Cholesky (no points to eliminate), 20 iterations like ORB-SLAM3.
OptimizerOptions essentialGraphOptions();

}  // namespace mvp
