#include "backend/essential_graph.hpp"

#include "backend/optimizer.hpp"
#include "core/error.hpp"
#include "factors/plan_prior_factor.hpp"
#include "factors/relative_4dof_factor.hpp"

namespace mvp {

OptimizerOptions essentialGraphOptions() {
  OptimizerOptions options;
  options.linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_iterations = 20;
  return options;
}

EssentialGraphResult optimizeEssentialGraph(const EssentialGraphProblem& problem, const OptimizerOptions& options) {
  const std::size_t n = problem.poses.size();
  const auto check = [&](std::size_t k, const char* what) {
    if (k >= n) throw Error("essential graph", what, "keyframe " + std::to_string(k) + " of " + std::to_string(n));
  };
  if (problem.fixed.empty() && problem.plan_targets.empty()) {
    throw Error("essential graph", "fixed", "no gauge: fix a keyframe or give plan targets");
  }
  Values values;
  FactorGraph graph;
  for (std::size_t k = 0; k < n; ++k) values.insertPose(X(k), problem.poses[k], /*four_dof=*/true);
  for (const PoseGraphEdge& e : problem.edges) {
    check(e.i, "edges"), check(e.j, "edges");
    graph.emplace<Relative4DofFactor>(X(e.i), X(e.j), e.relative, e.sigma_yaw, e.sigma_translation);
  }
  for (std::size_t k : problem.fixed) {
    check(k, "fixed");
    graph.fix(X(k));
  }
  for (const PlanTarget& p : problem.plan_targets) {
    check(p.keyframe, "plan_targets");
    graph.emplace<PlanPriorFactor>(X(p.keyframe), p.target, p.wall_normals, PlanPriorWeights::propagation());
  }
  Optimizer optimizer(options);
  const OptimizationSummary summary = optimizer.optimize(graph, values);
  EssentialGraphResult result;
  for (std::size_t k = 0; k < n; ++k) result.poses.push_back(values.pose(X(k)));
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.converged = summary.converged;
  return result;
}

}  // namespace mvp
