#include "frontend/loop/loop_correction.hpp"

#include <set>

#include "backend/essential_graph.hpp"
#include "core/error.hpp"
#include "factors/relative_4dof_factor.hpp"

namespace mvp {

LoopCorrectionParams LoopCorrectionParams::fromConfig(const ConfigNode& node) {
  LoopCorrectionParams p;
  p.sigmas = RelativeEdgeSigmas::fromConfig(node);
  p.strong_covisibility = node.getInRange<int>("strong_covisibility", p.strong_covisibility, 1, 100000);
  p.loop_sigma_yaw_rad = node.getInRange<double>("loop_sigma_yaw_rad", p.loop_sigma_yaw_rad, 1e-9, 10.0);
  p.loop_sigma_m = node.getInRange<double>("loop_sigma_m", p.loop_sigma_m, 1e-9, 100.0);
  p.exterior_priors_only = node.get<bool>("exterior_priors_only", p.exterior_priors_only);
  return p;
}

LoopSolution solveLoopCorrection(const Map& map, const std::vector<LoopEdge>& loops, const LoopCorrectionParams& params) {
  if (map.keyFrames().empty()) throw Error("loop correction", "map", "has no keyframes");
  std::map<KeyFrameId, std::size_t> index;
  EssentialGraphProblem problem;
  for (const auto& [id, kf] : map.keyFrames()) {
    index.emplace(id, problem.poses.size());
    problem.poses.push_back(kf.T_world_imu);
  }
  const auto edge = [&](KeyFrameId a, KeyFrameId b) {
    const SE3& T_a = map.keyFrame(a).T_world_imu;
    const SE3& T_b = map.keyFrame(b).T_world_imu;
    const auto [sigma_yaw, sigma_translation] = params.sigmas.between(T_a, T_b);
    problem.edges.push_back({index.at(a), index.at(b), Relative4DofFactor::relativeOf(T_a, T_b), sigma_yaw, sigma_translation});
  };
  std::set<std::pair<KeyFrameId, KeyFrameId>> linked;
  for (const auto& [id, kf] : map.keyFrames()) {
    if (kf.previous && map.hasKeyFrame(*kf.previous) && linked.emplace(*kf.previous, id).second) edge(*kf.previous, id);
    for (const auto& [other, shared] : map.covisibleKeyFrames(id, params.strong_covisibility)) {
      if (other < id && linked.emplace(other, id).second) edge(other, id);
    }
    if (kf.plan_prior && (kf.plan_prior->exterior || !params.exterior_priors_only)) problem.plan_targets.push_back({index.at(id), kf.plan_prior->target, kf.plan_prior->normals});
  }
  for (const LoopEdge& loop : loops) {
    if (!map.hasKeyFrame(loop.loop) || !map.hasKeyFrame(loop.current)) continue;  // culled since
    problem.edges.push_back({index.at(loop.loop), index.at(loop.current), loop.relative, params.loop_sigma_yaw_rad,
                             params.loop_sigma_m});
  }
  problem.fixed.push_back(0);
  const EssentialGraphResult result = optimizeEssentialGraph(problem, essentialGraphOptions());
  LoopSolution solution;
  for (const auto& [id, k] : index) {
    solution.before.emplace(id, problem.poses[k]);
    solution.after.emplace(id, result.poses[k]);
  }
  solution.initial_cost = result.initial_cost;
  solution.final_cost = result.final_cost;
  return solution;
}

LoopWriteBack applyLoopSolution(Map& map, const LoopSolution& solution) {
  LoopWriteBack written;
  if (solution.after.empty()) return written;
  std::map<KeyFrameId, SE3> deltas;
  for (const auto& [id, after] : solution.after) deltas.emplace(id, after * solution.before.at(id).inverse());
  written.newest_delta = deltas.rbegin()->second;
  for (auto& [id, unused] : map.keyFrames()) {
    const auto it = deltas.find(id);
    const SE3& delta = it != deltas.end() ? it->second : written.newest_delta;
    if (it == deltas.end()) deltas.emplace(id, delta);
    map.keyFrame(id).move(delta);
    ++written.keyframes_moved;
  }
  for (const auto& [id, unused] : map.mapPoints()) {
    MapPoint& point = map.mapPoint(id);
    auto it = deltas.find(point.reference.keyframe);
    if (it == deltas.end() || !map.hasKeyFrame(point.reference.keyframe)) {
      KeyFrameId newest = 0;
      for (const Observation& o : point.observations) newest = std::max(newest, o.keyframe);
      it = deltas.find(newest);
    }
    if (it == deltas.end()) continue;
    point.move(it->second);
    ++written.points_moved;
  }
  return written;
}

}  // namespace mvp
