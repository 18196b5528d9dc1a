#pragma once
// Identifiers of the shared map. Keyframes and map points are addressed by id, never by pointer, so a
// map can be copied, merged or serialized and nothing dangles; ids come from one IdSource per Atlas, so
// they stay unique across all its maps and map merging never renumbers. A keyframe id is also the index
// of its variables in the backend (X(id), V(id), B(id)), a map point id that of L(id).
#include <atomic>
#include <compare>
#include <cstdint>

namespace mvp {

using KeyFrameId = std::uint64_t;
using MapPointId = std::uint64_t;
using MapId = std::uint64_t;

// Keypoint `keypoint` of rig camera `camera` in keyframe `keyframe`.
struct Observation {
  KeyFrameId keyframe = 0;
  int camera = 0;
  int keypoint = 0;
  auto operator<=>(const Observation&) const = default;
};

class IdSource {
 public:
  KeyFrameId nextKeyFrame() { return next_keyframe_++; }
  MapPointId nextMapPoint() { return next_point_++; }
  MapId nextMap() { return next_map_++; }

 private:
  std::atomic<KeyFrameId> next_keyframe_{0};
  std::atomic<MapPointId> next_point_{0};
  std::atomic<MapId> next_map_{0};
};

}  // namespace mvp
