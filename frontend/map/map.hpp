#pragma once
// One map: keyframes and map points owned by id, with their observations kept consistent on both
// sides (a point lists its observations, the keyframe's slot names the point).
//
// Thread safety. Tracking reads the map while local mapping changes it (and, later, loop closing). The
// Map's own methods do not lock: most real operations span several calls (search by projection reads
// hundreds of points, fusion moves observations and then erases a point), and locking per call would
// let the other thread see half-done changes. Instead every Map carries one std::shared_mutex: readers
// hold a std::shared_lock over their whole read (tracking's search), writers a std::unique_lock over
// their whole change (keyframe insertion, triangulation, fusion, culling). Optimizations copy the state
// into backend Values under a shared lock, solve without any lock, and write back under a unique lock,
// skipping entities erased meanwhile (ids make that check trivial). The single-threaded mode
// (pipeline.threads: 0) takes the same locks uncontended.
#include <map>
#include <memory>
#include <shared_mutex>
#include <vector>

#include "core/rig.hpp"
#include "frontend/map/keyframe.hpp"
#include "frontend/map/map_point.hpp"

namespace mvp {

class Map {
 public:
  Map(MapId id, std::shared_ptr<IdSource> ids);
  explicit Map(MapId id = 0) : Map(id, std::make_shared<IdSource>()) {}

  MapId id() const { return id_; }
  std::shared_mutex& mutex() const { return mutex_; }

  // Takes the keyframe (its id is assigned here; its point slots are sized to its features and must
  // be empty). Throws mvp::Error when its previous keyframe is not in this map.
  KeyFrameId addKeyFrame(KeyFrame keyframe);
  // A new point at `position` created by `reference` (which becomes its first observation); descriptor,
  // normal and distances are computed from it. Throws mvp::Error when the slot is taken.
  MapPointId addMapPoint(const Eigen::Vector3d& position, const Observation& reference, const Rig& rig);

  // Links a keypoint to a point (both sides). Throws when the keypoint already observes a point or the
  // point already has an observation in the same keyframe and camera.
  void addObservation(MapPointId point, const Observation& observation);
  // Unlinks it; a point left without observations is erased.
  void eraseObservation(MapPointId point, const Observation& observation);
  void eraseMapPoint(MapPointId point);
  // Erases the keyframe and its observations (points left unobserved go with it).
  void eraseKeyFrame(KeyFrameId keyframe);
  // Fusion of duplicates: `from`'s observations move to `into` (those whose keyframe and camera already
  // observe `into` are dropped) and its tracking statistics add to `into`'s, then `from` is erased and
  // `into`'s descriptor and geometry updated.
  void replaceMapPoint(MapPointId from, MapPointId into, const Rig& rig);
  // Map merging: every keyframe and point of `other` moves into this map with its id (ids come from the
  // Atlas's one IdSource), leaving `other` empty. Throws mvp::Error when an id is in both.
  void absorb(Map& other);

  // The observation's descriptor with the least median Hamming distance to the others.
  void updateDescriptor(MapPointId point);
  // Mean viewing direction and scale range (from the reference observation's distance and level).
  void updateNormalAndDistances(MapPointId point, const Rig& rig);

  // Keyframes sharing at least `min_shared` map points with `keyframe` (itself excluded), most shared
  // first, ties by id: the local window of tracking and local BA. Computed from the observations on each
  // call (no cached covisibility graph to keep consistent).
  std::vector<std::pair<KeyFrameId, int>> covisibleKeyFrames(KeyFrameId keyframe, int min_shared = 1) const;

  bool hasKeyFrame(KeyFrameId id) const { return keyframes_.count(id) > 0; }
  bool hasMapPoint(MapPointId id) const { return points_.count(id) > 0; }
  const KeyFrame& keyFrame(KeyFrameId id) const;
  KeyFrame& keyFrame(KeyFrameId id);
  const MapPoint& mapPoint(MapPointId id) const;
  MapPoint& mapPoint(MapPointId id);
  const std::map<KeyFrameId, KeyFrame>& keyFrames() const { return keyframes_; }
  const std::map<MapPointId, MapPoint>& mapPoints() const { return points_; }

 private:
  std::optional<MapPointId>& slot(const Observation& observation);
  void checkObservation(const Observation& observation) const;

  MapId id_;
  std::shared_ptr<IdSource> ids_;
  mutable std::shared_mutex mutex_;
  // Ordered maps: iteration order is the id order, so results do not depend on hashing.
  std::map<KeyFrameId, KeyFrame> keyframes_;
  std::map<MapPointId, MapPoint> points_;
};

}  // namespace mvp
