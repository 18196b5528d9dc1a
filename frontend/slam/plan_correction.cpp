#include "frontend/slam/plan_correction.hpp"

#include <cmath>
#include <map>

#include "core/pipeline/plan_correction_deltas.hpp"
#include "factors/plan_prior_factor.hpp"

namespace mvp {
namespace {

// |n_a . n_b| above this: the same wall direction (the association's parallel test).
constexpr double kParallelDot = 0.9;

void mergePrior(KeyFrame& keyframe, const PlanPriorTarget& prior) {
  const std::vector<Eigen::Vector3d> earlier = keyframe.plan_prior ? keyframe.plan_prior->normals : std::vector<Eigen::Vector3d>{};
  const bool exterior = prior.exterior || (keyframe.plan_prior && keyframe.plan_prior->exterior);
  keyframe.plan_prior = KeyFrame::PlanPrior{prior.target, mergeWallNormals(earlier, prior.normals, kParallelDot), exterior};
}

}  // namespace

PlanCorrectionSummary applyPlanCorrection(Map& map, const PlanCorrectionMessage& correction) {
  PlanCorrectionSummary summary;
  if (correction.map != map.id() || correction.keyframes.empty()) return summary;
  std::vector<KeyFrameId> ids;
  for (const auto& [id, unused] : map.keyFrames()) ids.push_back(id);
  const std::map<KeyFrameId, SE3> applied = keyframeDeltas(correction, ids);
  for (const auto& [id, delta] : applied) {
    KeyFrame& kf = map.keyFrame(id);
    kf.move(delta);
    // An earlier wall's target moves with its keyframe: left where it was, it would pull the keyframe
    // back from this correction in every later BA (along this wall's normal and in yaw).
    if (kf.plan_prior) kf.plan_prior->target = delta * kf.plan_prior->target;
  }
  summary.keyframes_moved = applied.size();
  if (applied.empty()) return summary;
  summary.newest_delta = applied.rbegin()->second;

  for (const auto& [id, unused] : map.mapPoints()) {
    MapPoint& point = map.mapPoint(id);
    const SE3* delta = nullptr;
    KeyFrameId newest = 0;
    for (const Observation& o : point.observations) {
      const auto it = applied.find(o.keyframe);
      if (it != applied.end() && (!delta || o.keyframe > newest)) {
        delta = &it->second;
        newest = o.keyframe;
      }
    }
    if (!delta) continue;
    point.move(*delta);
    ++summary.points_moved;
  }
  for (const PlanPriorTarget& prior : correction.priors) {
    if (!map.hasKeyFrame(prior.keyframe)) continue;
    mergePrior(map.keyFrame(prior.keyframe), prior);
    ++summary.priors_set;
  }
  return summary;
}

}  // namespace mvp
