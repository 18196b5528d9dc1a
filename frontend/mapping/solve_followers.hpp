#pragma once
// What a map gained while a long solve held none of its locks (threaded, the full BA after a loop runs
// beside local mapping): the keyframes newer than every solved one, and the points the solve did not
// hold. Written back alone, the solution would leave them where the old poses put them, a step between
// the newest solved keyframe and the ones tracking added after it (ORB-SLAM3 carries them through its
// spanning tree the same way). Each newer keyframe moves as its predecessor (`previous`) did, its
// velocity turned alike; each point the solve did not hold (made meanwhile) moves as its reference keyframe did.
//
// The caller holds the map's unique lock.
#include <cstddef>
#include <map>
#include <set>

#include "frontend/map/map.hpp"

namespace mvp {

struct FollowedSolve {
  std::size_t keyframes = 0;
  std::size_t points = 0;
};

// `moved`: each solved keyframe's motion (new pose * old pose^-1); `solved_points`: the points the
// solve held (already written).
FollowedSolve followSolve(Map& map, const std::map<KeyFrameId, SE3>& moved, const std::set<MapPointId>& solved_points);

}  // namespace mvp
