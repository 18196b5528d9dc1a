#include "frontend/mapping/solve_followers.hpp"

#include <vector>

namespace mvp {

FollowedSolve followSolve(Map& map, const std::map<KeyFrameId, SE3>& moved, const std::set<MapPointId>& solved_points) {
  FollowedSolve followed;
  if (moved.empty()) return followed;
  std::map<KeyFrameId, SE3> motions = moved;
  std::vector<KeyFrameId> newer;
  for (auto it = map.keyFrames().upper_bound(moved.rbegin()->first); it != map.keyFrames().end(); ++it) newer.push_back(it->first);
  for (const KeyFrameId id : newer) {  // in id order: a predecessor has moved before its successor
    KeyFrame& kf = map.keyFrame(id);
    const auto previous = kf.previous ? motions.find(*kf.previous) : motions.end();
    if (previous == motions.end()) continue;
    const SE3 motion = previous->second;
    kf.move(motion);
    motions.emplace(id, motion);
    ++followed.keyframes;
  }
  for (const auto& [id, unused] : map.mapPoints()) {
    if (solved_points.count(id)) continue;
    MapPoint& point = map.mapPoint(id);
    const auto motion = motions.find(point.reference.keyframe);
    if (motion == motions.end()) continue;
    point.move(motion->second);
    ++followed.points;
  }
  return followed;
}

}  // namespace mvp
