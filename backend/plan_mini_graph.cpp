#include "backend/plan_mini_graph.hpp"

#include <algorithm>
#include <set>

#include "backend/optimizer.hpp"
#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"
#include "factors/plan_prior_factor.hpp"
#include "factors/plane_alignment_factor.hpp"
#include "factors/plane_projection_factor.hpp"
#include "factors/pose_prior_4dof_factor.hpp"
#include "factors/relative_4dof_factor.hpp"

namespace mvp {
namespace {

// The hold of the window's oldest keyframe removes just the gauge freedom a single wall leaves: stiff
// along the wall and vertically, nearly free across it and in yaw. Holding it hard in every direction
// would resist the very correction the wall asks for (in tests/backend/plan_mini_graph_test.cpp a fixed
// drifted keyframe left 0.51 of 0.75 m of error); holding it weakly in every direction (10 m) let the
// keyframes slide 11 m along the wall on a real map, where the observers' normals differ by a few
// milliradians and sliding along the wall is the cheapest way to trade their distances.
constexpr double kGaugeSigmaFree_m = 10.0;    // across the wall
constexpr double kGaugeSigmaHeld_m = 0.01;    // along it and vertically
constexpr double kGaugeSigmaYaw_rad = 1.0;

// Observers, the span between them, their covisibility neighbours; the most recent `cap` of those.
std::vector<std::size_t> freeKeyframes(const MiniGraphProblem& p, std::size_t cap) {
  std::set<std::size_t> free;
  std::size_t first = p.poses.size(), last = 0;
  for (const WallObservationOf& o : p.observations) first = std::min(first, o.keyframe), last = std::max(last, o.keyframe);
  for (std::size_t k = first; k <= last; ++k) free.insert(k);
  for (const auto& [a, b] : p.covisibility) {
    const bool a_observes = a >= first && a <= last, b_observes = b >= first && b <= last;
    if (a_observes) free.insert(b);
    if (b_observes) free.insert(a);
  }
  std::vector<std::size_t> out(free.begin(), free.end());
  if (out.size() > cap) out.erase(out.begin(), out.end() - static_cast<long>(cap));
  return out;
}

}  // namespace

MiniGraphParams MiniGraphParams::fromConfig(const ConfigNode& node) {
  MiniGraphParams p;
  auto sigma = [&](const char* key, double fallback) { return node.getInRange<double>(key, fallback, 1e-9, 1e3); };
  p.alignment_sigma_angle = sigma("alignment_sigma_angle", p.alignment_sigma_angle);
  p.alignment_sigma_distance = sigma("alignment_sigma_distance", p.alignment_sigma_distance);
  p.projection_sigma_angle = sigma("projection_sigma_angle", p.projection_sigma_angle);
  p.projection_sigma_distance = sigma("projection_sigma_distance", p.projection_sigma_distance);
  p.relative_sigma_yaw = sigma("relative_sigma_yaw", p.relative_sigma_yaw);
  p.relative_sigma_translation = sigma("relative_sigma_translation", p.relative_sigma_translation);
  p.max_window = node.getInRange<std::size_t>("max_window", p.max_window, 1, 100000);
  return p;
}

MiniGraphResult alignToPlan(const MiniGraphProblem& p, const MiniGraphParams& params) {
  if (p.observations.empty()) throw Error("plan mini-graph", "observations", "the detected wall has no observer");
  for (const WallObservationOf& o : p.observations) {
    if (o.keyframe >= p.poses.size()) throw Error("plan mini-graph", "observations", "keyframe index out of range");
  }
  for (const auto& [a, b] : p.covisibility) {
    if (a >= p.poses.size() || b >= p.poses.size()) throw Error("plan mini-graph", "covisibility", "keyframe index out of range");
  }
  const std::vector<std::size_t> free = freeKeyframes(p, params.max_window);
  const std::set<std::size_t> in_window(free.begin(), free.end());

  Values values;
  FactorGraph graph;
  for (std::size_t k : free) values.insertPose(X(k), p.poses[k], /*four_dof=*/true);
  values.insertVerticalPlane(W(0), p.detected);
  values.insertVerticalPlane(F(0), p.plan);
  graph.fix(F(0));
  graph.emplace<PlaneAlignmentFactor>(W(0), F(0), params.alignment_sigma_angle, params.alignment_sigma_distance);
  for (const WallObservationOf& o : p.observations) {
    if (!in_window.count(o.keyframe)) continue;  // beyond the window cap
    graph.emplace<PlaneProjectionFactor>(X(o.keyframe), W(0), o.normal_body, o.distance_body,
                                         params.projection_sigma_angle, params.projection_sigma_distance);
  }
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 1; i < free.size(); ++i) {
    if (free[i] == free[i - 1] + 1) edges.insert({free[i - 1], free[i]});
  }
  for (const auto& [a, b] : p.covisibility) {
    if (in_window.count(a) && in_window.count(b) && a != b) edges.insert({std::min(a, b), std::max(a, b)});
  }
  for (const auto& [i, j] : edges) {
    graph.emplace<Relative4DofFactor>(X(i), X(j), Relative4DofFactor::relativeOf(p.poses[i], p.poses[j]),
                                      params.relative_sigma_yaw, params.relative_sigma_translation);
  }
  // The map's first keyframe is the plan anchor (the initial pose) until a correction exists: the gauge.
  const std::size_t oldest = free.front();
  if (oldest == 0 && !p.earlier_correction) {
    graph.fix(X(0));
  } else {
    const Eigen::Vector3d n = p.plan.normal();
    const std::vector<Eigen::Vector3d> held{Eigen::Vector3d(-n.y(), n.x(), 0.0), Eigen::Vector3d::UnitZ()};
    const double tau = 1.0 / (kGaugeSigmaFree_m * kGaugeSigmaFree_m);
    const PlanPriorWeights gauge{1.0 / (kGaugeSigmaHeld_m * kGaugeSigmaHeld_m) - tau, tau,
                                 1.0 / (kGaugeSigmaYaw_rad * kGaugeSigmaYaw_rad)};
    graph.emplace<PlanPriorFactor>(X(oldest), p.poses[oldest], held, gauge);
  }

  OptimizerOptions options;
  options.linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  Optimizer optimizer(options);
  const OptimizationSummary summary = optimizer.optimize(graph, values);
  MiniGraphResult result;
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.detected = values.verticalPlane(W(0));
  for (std::size_t k : free) result.targets.push_back({k, values.pose(X(k)), p.plan.normal()});
  return result;
}

}  // namespace mvp
