#include "backend/plan_mini_graph.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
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

// The hold of the window's oldest keyframe: stiff along the wall and vertically, where a single wall
// leaves the window free; across it and in yaw as the drift since its reference allows. Holding it hard
// in every direction would resist the very correction the wall asks for (in
// tests/backend/plan_mini_graph_test.cpp a fixed drifted keyframe left 0.51 of 0.75 m of error); holding
// it weakly in every direction (10 m) let the keyframes slide 11 m along the wall on a real map, where
// the observers' normals differ by a few milliradians and sliding along the wall is the cheapest way to
// trade their distances.
constexpr double kGaugeSigmaHeld_m = 0.01;    // along it and vertically

struct ChainSigmas {
  double yaw = 0.0, translation = 0.0;                 // the relative chain's drift, marginalized
  double initial_yaw = 0.0, initial_translation = 0.0; // the initial pose's own, when the chain starts there
  double totalYaw() const { return std::hypot(yaw, initial_yaw); }
  double totalTranslation() const { return std::hypot(translation, initial_translation); }
};

// How firmly `oldest` is placed: by the last placed keyframe before it (an earlier correction, else the
// map's first keyframe with the plan anchor's own uncertainty) and the relative chain from there. Any
// wall places a keyframe's yaw; across this wall only a parallel one does: a keyframe a perpendicular
// wall placed is where the drift left it along this wall's normal (floor_1: walls along a corridor
// placed its keyframes across it, and the first wall across the corridor's end, 0.34 m off after a
// 2 % long walk, moved them 0.15 m, held by the keyframe the last side wall had placed 7 s before).
ChainSigmas chainSigmas(const MiniGraphProblem& p, std::size_t oldest, const RelativeEdgeSigmas& sigmas, double parallel_dot) {
  const Eigen::Vector3d n = p.plan.normal();
  std::optional<std::size_t> yaw_from, translation_from;
  for (const PlacedKeyframe& placed : p.corrected) {
    if (placed.keyframe >= oldest) continue;
    yaw_from = std::max(yaw_from.value_or(0), placed.keyframe);
    const bool across = std::any_of(placed.wall_normals.begin(), placed.wall_normals.end(),
                                    [&](const Eigen::Vector3d& m) { return std::abs(m.dot(n)) >= parallel_dot; });
    if (across) translation_from = std::max(translation_from.value_or(0), placed.keyframe);
  }
  double yaw2 = 0.0, translation2 = 0.0;
  for (std::size_t k = std::min(yaw_from.value_or(0), translation_from.value_or(0)); k < oldest; ++k) {
    const auto [yaw, translation] = sigmas.between(p.poses[k], p.poses[k + 1], p.seams.count(k + 1) > 0);
    if (k >= yaw_from.value_or(0)) yaw2 += yaw * yaw;
    if (k >= translation_from.value_or(0)) translation2 += translation * translation;
  }
  ChainSigmas chain{std::sqrt(yaw2), std::sqrt(translation2)};
  if (!yaw_from) chain.initial_yaw = p.initial_sigma_yaw_rad;
  if (!translation_from) chain.initial_translation = p.initial_sigma_m;
  return chain;
}

// The factor by which a model sigma must grow so that `offset` is `sigmas` times the combined sigma of
// the model and the fixed parts (the plan's tolerance, the anchor's uncertainty); 1 when it already is.
double inflation(double offset, double sigmas, double model_sigma, double fixed_sigma) {
  if (sigmas <= 0.0 || model_sigma <= 0.0) return 1.0;
  const double needed2 = std::pow(offset / sigmas, 2) - fixed_sigma * fixed_sigma;
  return needed2 > model_sigma * model_sigma ? std::sqrt(needed2) / model_sigma : 1.0;
}

// The drift model scaled to what this wall says: its offset across the face and its turn against the
// chain's sigmas from the last placed keyframe up to the first observer. What the anchor's uncertainty
// explains is not drift: an initial pose known to be off moves the window rigidly.
RelativeEdgeSigmas driftModelFor(const MiniGraphProblem& p, std::size_t first_observer, double sigma_angle,
                                 const MiniGraphParams& params) {
  RelativeEdgeSigmas model = params.relative;
  const ChainSigmas chain = chainSigmas(p, first_observer, model, params.parallel_dot);
  const double offset = p.plan.signedDistance(p.detected_centre);
  const double turn = std::remainder(p.detected.azimuth - p.plan.azimuth, 2 * M_PI);
  const double yaw_scale = inflation(turn, params.drift_inflation_sigmas, chain.yaw, std::hypot(sigma_angle, chain.initial_yaw));
  const double translation_scale = inflation(offset, params.drift_inflation_sigmas, chain.translation,
                                             std::hypot(p.plan_tolerance_m, chain.initial_translation));
  model.yaw_rad *= yaw_scale, model.yaw_per_m *= yaw_scale, model.yaw_per_rad *= yaw_scale;
  model.translation_m *= translation_scale, model.translation_per_m *= translation_scale;
  return model;
}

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
  p.wall_end_sigma_m = node.getInRange<double>("wall_end_sigma_m", p.wall_end_sigma_m, 0.0, 10.0);
  p.projection_sigma_angle = sigma("projection_sigma_angle", p.projection_sigma_angle);
  p.projection_sigma_distance = sigma("projection_sigma_distance", p.projection_sigma_distance);
  p.relative = RelativeEdgeSigmas::fromConfig(node);
  p.max_window = node.getInRange<std::size_t>("max_window", p.max_window, 1, 100000);
  p.drift_inflation_sigmas = node.getInRange<double>("drift_inflation_sigmas", p.drift_inflation_sigmas, 0.0, 1e3);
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
  if (!(p.detected_length_m > 0.0) || !(p.plan_tolerance_m > 0.0)) {
    throw Error("plan mini-graph", "alignment", "the wall length and the plan tolerance must be positive");
  }
  const double sigma_angle = std::max(params.alignment_sigma_angle, std::sqrt(2.0) * params.wall_end_sigma_m / p.detected_length_m);
  graph.emplace<PlaneAlignmentFactor>(W(0), F(0), sigma_angle, p.plan_tolerance_m, p.detected_centre.head<2>());
  std::size_t first_observer = p.poses.size();
  for (const WallObservationOf& o : p.observations) first_observer = std::min(first_observer, o.keyframe);
  const RelativeEdgeSigmas model = driftModelFor(p, first_observer, sigma_angle, params);
  for (const WallObservationOf& o : p.observations) {
    if (!in_window.count(o.keyframe)) continue;  // beyond the window cap
    graph.emplace<PlaneProjectionFactor>(X(o.keyframe), W(0), o.normal_body, o.distance_body,
                                         params.projection_sigma_angle, params.projection_sigma_distance,
                                         p.detected_centre.head<2>());
  }
  std::set<std::pair<std::size_t, std::size_t>> covisible;
  for (const auto& [a, b] : p.covisibility) {
    if (in_window.count(a) && in_window.count(b) && a != b) covisible.insert({std::min(a, b), std::max(a, b)});
  }
  std::set<std::pair<std::size_t, std::size_t>> edges = covisible;
  for (std::size_t i = 1; i < free.size(); ++i) {
    if (free[i] == free[i - 1] + 1) edges.insert({free[i - 1], free[i]});
  }
  for (const auto& [i, j] : edges) {
    const bool over_seam = j == i + 1 && p.seams.count(j) && !covisible.count({i, j});
    const auto [sigma_yaw, sigma_translation] = model.between(p.poses[i], p.poses[j], over_seam);
    graph.emplace<Relative4DofFactor>(X(i), X(j), Relative4DofFactor::relativeOf(p.poses[i], p.poses[j]), sigma_yaw,
                                      sigma_translation);
  }
  // The map's first keyframe is the plan anchor (the initial pose) until a correction exists: the gauge,
  // fixed when the anchor is exact.
  const std::size_t oldest = free.front();
  if (oldest == 0 && !p.earlier_correction && p.initial_sigma_m <= 0.0 && p.initial_sigma_yaw_rad <= 0.0) {
    graph.fix(X(0));
  } else {
    const Eigen::Vector3d n = p.plan.normal();
    const std::vector<Eigen::Vector3d> held{Eigen::Vector3d(-n.y(), n.x(), 0.0), Eigen::Vector3d::UnitZ()};
    const ChainSigmas chain = chainSigmas(p, oldest, model, params.parallel_dot);
    const double floor = model.translation_m;  // an oldest keyframe right after its reference
    const double tau = 1.0 / std::pow(std::max(chain.totalTranslation(), floor), 2);
    const PlanPriorWeights gauge{std::max(1.0 / (kGaugeSigmaHeld_m * kGaugeSigmaHeld_m) - tau, 0.0), tau,
                                 1.0 / std::pow(std::max(chain.totalYaw(), model.yaw_rad), 2)};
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
  result.relative = model;
  for (std::size_t k : free) result.targets.push_back({k, values.pose(X(k)), p.plan.normal()});
  return result;
}

}  // namespace mvp
