#pragma once
// Culling of redundant keyframes (ORB-SLAM3's KeyFrameCulling, monocular-inertial): a keyframe whose map
// points are, for 90 % of them, seen by at least three other keyframes at the same or a finer scale adds
// nothing the map does not already hold, and only makes every later BA larger. Its IMU link goes with
// it: the next keyframe's preintegration is concatenated with the culled one's, so the chain stays
// whole. That link must stay short enough for the preintegration to hold: ORB-SLAM3 culls a keyframe of
// the recent window (the last 21) only when its neighbours are less than 0.5 s apart, an older one
// (the IMU initialized) when they are less than 3 s apart, and, before the IMU's last refinement, a
// keyframe that did not move (standing still) when they are less than 3 s apart. The map's first
// keyframe and the two newest are never culled.
//
// The caller holds the map's unique lock.
#include <functional>
#include <vector>

#include "core/config/config.hpp"
#include "frontend/map/map.hpp"

namespace mvp {

struct KeyFrameCullingParams {
  double redundant_ratio = 0.9;   // ORB-SLAM3 (monocular)
  int min_other_observers = 3;    // ORB-SLAM3 thObs
  int recent_window = 21;         // ORB-SLAM3 Nd; no culling in maps with fewer keyframes
  double max_link_recent_s = 0.5;
  double max_link_s = 3.0;
  double still_distance_m = 0.02;  // ORB-SLAM3: "did not move" before the IMU's last refinement
  int max_candidates = 100;       // ORB-SLAM3 checks at most this many covisible keyframes

  // Keys: redundant_ratio, min_other_observers, recent_window, max_link_recent_s, max_link_s,
  // still_distance_m, max_candidates; all optional.
  static KeyFrameCullingParams fromConfig(const ConfigNode& node);
};

struct KeyFrameCullingState {
  bool imu_initialized = false;
  bool imu_refined = false;  // the last refinement done: the still-keyframe rule no longer applies
};

// Culls among the keyframes covisible with `current`. `before_erase(culled, previous)` runs just before a
// keyframe is erased (the owner re-references what pointed at it, e.g. frame poses). Returns the ids culled.
std::vector<KeyFrameId> cullRedundantKeyFrames(Map& map, KeyFrameId current, const KeyFrameCullingState& state,
                                               const KeyFrameCullingParams& params,
                                               const std::function<void(KeyFrameId, KeyFrameId)>& before_erase = {});

}  // namespace mvp
