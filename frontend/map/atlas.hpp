#pragma once
// The set of maps of one run: tracking works in the active map; when relocalization fails a new map
// becomes active and the old ones are kept for merging. Ids come from one IdSource, so keyframe and
// map point ids are unique across all maps.
//
// Thread safety: the Atlas's mutex guards the list of maps and which one is active; the contents of a
// map are guarded by that map's own mutex (see map.hpp). Maps are held by unique_ptr, so a Map&
// stays valid while other maps are created.
#include <memory>
#include <mutex>
#include <vector>

#include "frontend/map/map.hpp"

namespace mvp {

class Atlas {
 public:
  Atlas();

  // A new empty map, made the active one.
  Map& createMap();
  // The active map; throws mvp::Error when there is none yet.
  Map& activeMap();
  const Map& activeMap() const;
  void setActiveMap(MapId id);
  // Drops a map that is not the active one (one merged into another, left empty). Nothing may hold a
  // reference to it or its lock.
  void eraseMap(MapId id);
  Map& map(MapId id);
  std::size_t mapCount() const;
  std::vector<MapId> mapIds() const;

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<IdSource> ids_;
  std::vector<std::unique_ptr<Map>> maps_;
  Map* active_ = nullptr;
};

}  // namespace mvp
