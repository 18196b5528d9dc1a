#include "frontend/map/atlas.hpp"

#include "core/error.hpp"

namespace mvp {

Atlas::Atlas() : ids_(std::make_shared<IdSource>()) {}

Map& Atlas::createMap() {
  const std::lock_guard lock(mutex_);
  maps_.push_back(std::make_unique<Map>(ids_->nextMap(), ids_));
  active_ = maps_.back().get();
  return *active_;
}

Map& Atlas::activeMap() {
  const std::lock_guard lock(mutex_);
  if (!active_) throw Error("atlas", "", "there is no active map yet");
  return *active_;
}

const Map& Atlas::activeMap() const {
  const std::lock_guard lock(mutex_);
  if (!active_) throw Error("atlas", "", "there is no active map yet");
  return *active_;
}

void Atlas::setActiveMap(MapId id) {
  Map& chosen = map(id);
  const std::lock_guard lock(mutex_);
  active_ = &chosen;
}

void Atlas::eraseMap(MapId id) {
  const std::lock_guard lock(mutex_);
  if (active_ && active_->id() == id) throw Error("atlas", "", "map " + std::to_string(id) + " is the active one");
  std::erase_if(maps_, [&](const std::unique_ptr<Map>& m) { return m->id() == id; });
}

Map& Atlas::map(MapId id) {
  const std::lock_guard lock(mutex_);
  for (const auto& m : maps_) {
    if (m->id() == id) return *m;
  }
  throw Error("atlas", "", "no map " + std::to_string(id));
}

std::size_t Atlas::mapCount() const {
  const std::lock_guard lock(mutex_);
  return maps_.size();
}

std::vector<MapId> Atlas::mapIds() const {
  const std::lock_guard lock(mutex_);
  std::vector<MapId> ids;
  for (const auto& m : maps_) ids.push_back(m->id());
  return ids;
}

}  // namespace mvp
