#include "frontend/mapping/keyframe_culling.hpp"

#include <set>

namespace mvp {
namespace {

// Whether 90 % of the keyframe's points are seen by enough other keyframes at a comparable scale.
bool redundant(const Map& map, const KeyFrame& keyframe, const KeyFrameCullingParams& params) {
  std::size_t points = 0, redundant_points = 0;
  for (std::size_t c = 0; c < keyframe.points.size(); ++c) {
    for (std::size_t k = 0; k < keyframe.points[c].size(); ++k) {
      const auto& id = keyframe.points[c][k];
      if (!id || !map.hasMapPoint(*id)) continue;
      ++points;
      const int level = keyframe.cameras[c].keypoints[k].octave;
      std::set<KeyFrameId> others;
      for (const Observation& o : map.mapPoint(*id).observations) {
        if (o.keyframe == keyframe.id) continue;
        const KeyFrame& other = map.keyFrame(o.keyframe);
        if (other.cameras[static_cast<std::size_t>(o.camera)].keypoints[static_cast<std::size_t>(o.keypoint)].octave <= level + 1) {
          others.insert(o.keyframe);
        }
      }
      if (others.size() >= static_cast<std::size_t>(params.min_other_observers)) ++redundant_points;
    }
  }
  return points > 0 && static_cast<double>(redundant_points) > params.redundant_ratio * static_cast<double>(points);
}

KeyFrame* successor(Map& map, KeyFrameId id) {
  for (auto& [other_id, other] : map.keyFrames()) {
    if (other.previous == id) return &map.keyFrame(other_id);
  }
  return nullptr;
}

}  // namespace

KeyFrameCullingParams KeyFrameCullingParams::fromConfig(const ConfigNode& node) {
  KeyFrameCullingParams p;
  p.redundant_ratio = node.getInRange<double>("redundant_ratio", p.redundant_ratio, 0.0, 1.0);
  p.min_other_observers = node.getInRange<int>("min_other_observers", p.min_other_observers, 1, 100);
  p.recent_window = node.getInRange<int>("recent_window", p.recent_window, 2, 10000);
  p.max_link_recent_s = node.getInRange<double>("max_link_recent_s", p.max_link_recent_s, 0.0, 60.0);
  p.max_link_s = node.getInRange<double>("max_link_s", p.max_link_s, 0.0, 60.0);
  p.still_distance_m = node.getInRange<double>("still_distance_m", p.still_distance_m, 0.0, 10.0);
  p.max_candidates = node.getInRange<int>("max_candidates", p.max_candidates, 1, 10000);
  return p;
}

std::vector<KeyFrameId> cullRedundantKeyFrames(Map& map, KeyFrameId current, const KeyFrameCullingState& state,
                                               const KeyFrameCullingParams& params,
                                               const std::function<void(KeyFrameId, KeyFrameId)>& before_erase) {
  std::vector<KeyFrameId> culled;
  // The oldest keyframe of the recent window, counted back along the IMU chain.
  KeyFrameId window_start = current;
  for (int n = 0; n < params.recent_window; ++n) {
    const auto previous = map.keyFrame(window_start).previous;
    if (!previous || !map.hasKeyFrame(*previous)) break;
    window_start = *previous;
  }
  const KeyFrameId first = map.keyFrames().begin()->first;
  int checked = 0;
  for (const auto& [id, shared] : map.covisibleKeyFrames(current)) {
    if (++checked > params.max_candidates || map.keyFrames().size() <= static_cast<std::size_t>(params.recent_window)) break;
    if (id == first || id + 2 > current || !map.hasKeyFrame(id)) continue;
    const KeyFrame& kf = map.keyFrame(id);
    KeyFrame* next = successor(map, id);
    if (!kf.previous || !map.hasKeyFrame(*kf.previous) || !next || !kf.preintegration || !next->preintegration) continue;
    const KeyFrame& previous = map.keyFrame(*kf.previous);
    const double link = next->t - previous.t;
    const bool still = !state.imu_refined &&
                       (kf.T_world_imu.translation() - previous.T_world_imu.translation()).norm() < params.still_distance_m;
    const bool short_enough = link < params.max_link_recent_s ||
                              (((state.imu_initialized && id < window_start) || still) && link < params.max_link_s);
    // The cheap link test first: it rejects most candidates of the recent window.
    if (!short_enough || !redundant(map, kf, params)) continue;
    next->preintegration = std::make_shared<ImuPreintegrator>(ImuPreintegrator::concatenate(*kf.preintegration, *next->preintegration));
    if (before_erase) before_erase(id, previous.id);
    map.eraseKeyFrame(id);
    culled.push_back(id);
  }
  return culled;
}

}  // namespace mvp
