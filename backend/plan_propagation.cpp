#include "backend/plan_propagation.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "backend/optimizer.hpp"
#include "core/error.hpp"
#include "factors/plan_prior_factor.hpp"
#include "factors/relative_4dof_factor.hpp"

namespace mvp {
namespace {

// `normals` with those within `snap_dot` of `axis` (either way) replaced by it: the prior counts n n^T.
std::vector<Eigen::Vector3d> snappedTo(const Eigen::Vector3d& axis, std::vector<Eigen::Vector3d> normals, double snap_dot) {
  for (Eigen::Vector3d& m : normals) {
    if (std::abs(m.dot(axis)) >= snap_dot) m = axis;
  }
  return normals;
}

bool sameAxis(const std::vector<Eigen::Vector3d>& normals, const Eigen::Vector3d& n, double parallel_dot) {
  return std::any_of(normals.begin(), normals.end(),
                     [&](const Eigen::Vector3d& m) { return std::abs(m.dot(n)) >= parallel_dot; });
}

}  // namespace

PropagationParams PropagationParams::fromConfig(const ConfigNode& node) {
  PropagationParams p;
  p.backward_keyframes = node.getInRange<std::size_t>("backward_keyframes", p.backward_keyframes, 0, 100000);
  p.min_same_axis_priors = node.getInRange<int>("min_same_axis_priors", p.min_same_axis_priors, 0, 100000);
  p.parallel_dot = node.getInRange<double>("parallel_dot", p.parallel_dot, 0.0, 1.0);
  p.axis_snap_deg = node.getInRange<double>("axis_snap_deg", p.axis_snap_deg, 0.0, 45.0);
  p.relative = RelativeEdgeSigmas::fromConfig(node);
  p.prior = PlanPriorWeights::fromConfig(node.child("prior", true), p.prior);
  p.anchor_sigma_m = node.getInRange<double>("anchor_sigma_m", p.anchor_sigma_m, 1e-6, 100.0);
  p.anchor_sigma_yaw_rad = node.getInRange<double>("anchor_sigma_yaw_rad", p.anchor_sigma_yaw_rad, 1e-6, 10.0);
  return p;
}

PropagationResult propagateCorrection(const PropagationProblem& p, const PropagationParams& params) {
  const std::size_t n = p.poses.size();
  if (p.fresh.empty()) throw Error("plan propagation", "fresh", "no corrected targets to propagate");
  const auto check = [&](std::size_t k, const char* what) {
    if (k >= n) throw Error("plan propagation", what, "keyframe " + std::to_string(k) + " of " + std::to_string(n));
  };
  std::size_t fresh_begin = n;
  for (const CorrectedTarget& t : p.fresh) check(t.keyframe, "fresh"), fresh_begin = std::min(fresh_begin, t.keyframe);
  for (const StoredCorrection& c : p.previous) check(c.keyframe, "previous");
  for (const auto& [a, b] : p.covisibility) check(a, "covisibility"), check(b, "covisibility");
  const Eigen::Vector3d axis = p.fresh.front().wall_normal;

  // Anchor: the latest previous correction before the fresh span on the same axis. Without one, and with
  // an initial pose known to be off, the plan anchor itself: the error to absorb is the start's.
  std::optional<std::size_t> latest;
  for (const StoredCorrection& c : p.previous) {
    if (c.keyframe < fresh_begin && sameAxis(c.wall_normals, axis, params.parallel_dot)) {
      latest = std::max(latest.value_or(0), c.keyframe);
    }
  }
  const bool from_start = params.initialPoseUncertain() && p.anchor.has_value();
  const std::size_t start = latest.value_or(from_start ? 0 : fresh_begin);
  std::size_t begin = start > params.backward_keyframes ? start - params.backward_keyframes : 0;
  const auto sameAxisPriorsFrom = [&](std::size_t from) {
    int count = 0;
    for (const StoredCorrection& c : p.previous) {
      count += c.keyframe >= from && c.keyframe < fresh_begin && sameAxis(c.wall_normals, axis, params.parallel_dot);
    }
    return count;
  };
  const std::size_t step = std::max<std::size_t>(params.backward_keyframes, 1);
  while (begin > 0 && sameAxisPriorsFrom(begin) < params.min_same_axis_priors && sameAxisPriorsFrom(0) > sameAxisPriorsFrom(begin)) {
    begin = begin > step ? begin - step : 0;
  }

  Values values;
  FactorGraph graph;
  const std::size_t first = begin > 0 ? begin - 1 : 0;  // the fixed boundary keyframe (or the gauge)
  for (std::size_t k = first; k < n; ++k) values.insertPose(X(k), p.poses[k], /*four_dof=*/true);
  if (begin > 0 || !p.anchor || (p.previous.empty() && !params.initialPoseUncertain())) {
    graph.fix(X(first));
  } else {
    const double sigma_m = std::max(params.anchor_sigma_m, params.initial_sigma_m);
    const double sigma_yaw = std::max(params.anchor_sigma_yaw_rad, params.initial_sigma_yaw_rad);
    const PlanPriorWeights anchor{0.0, 1.0 / (sigma_m * sigma_m), 1.0 / (sigma_yaw * sigma_yaw)};
    graph.emplace<PlanPriorFactor>(X(0), *p.anchor, std::vector<Eigen::Vector3d>{}, anchor);
  }
  const RelativeEdgeSigmas model = p.relative.value_or(params.relative);
  const auto relativeEdge = [&](std::size_t i, std::size_t j, bool over_seam) {
    const auto [sigma_yaw, sigma_translation] = model.between(p.poses[i], p.poses[j], over_seam);
    graph.emplace<Relative4DofFactor>(X(i), X(j), Relative4DofFactor::relativeOf(p.poses[i], p.poses[j]), sigma_yaw,
                                      sigma_translation);
  };
  std::set<std::pair<std::size_t, std::size_t>> covisible;
  for (const auto& [a, b] : p.covisibility) {
    const std::size_t i = std::min(a, b), j = std::max(a, b);
    if (i < first || j == i || !covisible.insert({i, j}).second || j == i + 1) continue;
    relativeEdge(i, j, false);
  }
  for (std::size_t k = first; k + 1 < n; ++k) {
    relativeEdge(k, k + 1, p.seams.count(k + 1) && !covisible.count({k, k + 1}));
  }
  PropagationResult result;
  const double snap_dot = std::cos(params.axis_snap_deg * M_PI / 180.0);
  for (const StoredCorrection& c : p.previous) {
    if (c.keyframe < begin) continue;
    graph.emplace<PlanPriorFactor>(X(c.keyframe), c.target, snappedTo(axis, c.wall_normals, snap_dot), params.prior);
    result.same_axis_priors += c.keyframe < fresh_begin && sameAxis(c.wall_normals, axis, params.parallel_dot);
  }
  for (const CorrectedTarget& t : p.fresh) {
    graph.emplace<PlanPriorFactor>(X(t.keyframe), t.target, std::vector<Eigen::Vector3d>{t.wall_normal},
                                   params.prior);
  }
  OptimizerOptions options;
  options.linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  Optimizer optimizer(options);
  optimizer.optimize(graph, values);

  result.window_begin = begin;
  result.poses = p.poses;
  for (std::size_t k = begin; k < n; ++k) result.poses[k] = values.pose(X(k));
  return result;
}

}  // namespace mvp
