#include "frontend/map/map.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <utility>

#include "core/error.hpp"
#include "core/median.hpp"
#include "frontend/features/descriptor_distance.hpp"

namespace mvp {
namespace {

std::string describe(const Observation& o) {
  return "keyframe " + std::to_string(o.keyframe) + " camera " + std::to_string(o.camera) + " keypoint " +
         std::to_string(o.keypoint);
}

[[noreturn]] void fail(MapId map, const std::string& reason) {
  throw Error("map " + std::to_string(map), "", reason);
}

}  // namespace

Map::Map(MapId id, std::shared_ptr<IdSource> ids) : id_(id), ids_(std::move(ids)) {}

KeyFrameId Map::addKeyFrame(KeyFrame keyframe) {
  if (keyframe.previous && !hasKeyFrame(*keyframe.previous)) {
    fail(id_, "the previous keyframe " + std::to_string(*keyframe.previous) + " is not in this map");
  }
  keyframe.id = ids_->nextKeyFrame();
  keyframe.points.assign(keyframe.cameras.size(), {});
  for (std::size_t c = 0; c < keyframe.cameras.size(); ++c) keyframe.points[c].resize(keyframe.cameras[c].size());
  const KeyFrameId id = keyframe.id;
  keyframes_.emplace(id, std::move(keyframe));
  return id;
}

void Map::absorb(Map& other) {
  for (const auto& [id, kf] : other.keyframes_) {
    if (hasKeyFrame(id)) fail(id_, "keyframe " + std::to_string(id) + " of map " + std::to_string(other.id_) + " is here already");
  }
  for (const auto& [id, point] : other.points_) {
    if (hasMapPoint(id)) fail(id_, "map point " + std::to_string(id) + " of map " + std::to_string(other.id_) + " is here already");
  }
  keyframes_.merge(other.keyframes_);
  points_.merge(other.points_);
}

MapPointId Map::addMapPoint(const Eigen::Vector3d& position, const Observation& reference, const Rig& rig) {
  checkObservation(reference);
  if (slot(reference)) fail(id_, describe(reference) + " already observes a point");
  MapPoint point;
  point.id = ids_->nextMapPoint();
  point.position = position;
  point.reference = reference;
  const MapPointId id = point.id;
  points_.emplace(id, std::move(point));
  addObservation(id, reference);
  updateDescriptor(id);
  updateNormalAndDistances(id, rig);
  return id;
}

void Map::addObservation(MapPointId id, const Observation& observation) {
  checkObservation(observation);
  MapPoint& point = mapPoint(id);
  std::optional<MapPointId>& s = slot(observation);
  if (s) fail(id_, describe(observation) + " already observes point " + std::to_string(*s));
  for (const Observation& o : point.observations) {
    if (o.keyframe == observation.keyframe && o.camera == observation.camera) {
      fail(id_, "point " + std::to_string(id) + " is already observed by " + describe(o));
    }
  }
  point.observations.push_back(observation);
  s = id;
}

void Map::eraseObservation(MapPointId id, const Observation& observation) {
  MapPoint& point = mapPoint(id);
  const auto it = std::find(point.observations.begin(), point.observations.end(), observation);
  if (it == point.observations.end()) fail(id_, "point " + std::to_string(id) + " has no observation " + describe(observation));
  point.observations.erase(it);
  slot(observation).reset();
  if (point.observations.empty()) {
    points_.erase(id);
  } else if (point.reference == observation) {
    point.reference = point.observations.front();
  }
}

void Map::eraseMapPoint(MapPointId id) {
  const MapPoint& point = mapPoint(id);
  for (const Observation& o : point.observations) slot(o).reset();
  points_.erase(id);
}

void Map::eraseKeyFrame(KeyFrameId id) {
  const KeyFrame& keyframe = this->keyFrame(id);
  std::vector<std::pair<MapPointId, Observation>> links;
  for (std::size_t c = 0; c < keyframe.points.size(); ++c) {
    for (std::size_t k = 0; k < keyframe.points[c].size(); ++k) {
      if (keyframe.points[c][k]) {
        links.emplace_back(*keyframe.points[c][k], Observation{id, static_cast<int>(c), static_cast<int>(k)});
      }
    }
  }
  for (const auto& [point, observation] : links) eraseObservation(point, observation);
  // A later keyframe's inertial link now starts at a keyframe that no longer exists.
  for (auto& [other_id, other] : keyframes_) {
    if (other.previous == id) other.previous = keyframe.previous;
  }
  keyframes_.erase(id);
}

void Map::replaceMapPoint(MapPointId from, MapPointId into, const Rig& rig) {
  if (from == into) return;
  mapPoint(into);  // must exist
  const std::vector<Observation> moved = mapPoint(from).observations;
  // One landmark: its tracking statistics add up (ORB-SLAM's Replace).
  mapPoint(into).visible += mapPoint(from).visible;
  mapPoint(into).found += mapPoint(from).found;
  eraseMapPoint(from);
  for (const Observation& o : moved) {
    const std::vector<Observation>& present = mapPoint(into).observations;
    const bool same_image = std::any_of(present.begin(), present.end(), [&](const Observation& p) {
      return p.keyframe == o.keyframe && p.camera == o.camera;
    });
    if (!same_image) addObservation(into, o);
  }
  updateDescriptor(into);
  updateNormalAndDistances(into, rig);
}

void Map::updateDescriptor(MapPointId id) {
  MapPoint& point = mapPoint(id);
  std::vector<const unsigned char*> descriptors;
  for (const Observation& o : point.observations) {
    descriptors.push_back(keyFrame(o.keyframe).cameras[static_cast<std::size_t>(o.camera)].descriptor(
        static_cast<std::size_t>(o.keypoint)));
  }
  std::size_t best = 0;
  int best_median = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < descriptors.size(); ++i) {
    std::vector<int> distances;
    for (std::size_t j = 0; j < descriptors.size(); ++j) distances.push_back(descriptorDistance(descriptors[i], descriptors[j]));
    const int median = upperMedian(std::move(distances));
    if (median < best_median) {
      best_median = median;
      best = i;
    }
  }
  point.descriptor = cv::Mat(1, kOrbDescriptorBytes, CV_8UC1);
  std::copy_n(descriptors[best], kOrbDescriptorBytes, point.descriptor.ptr<unsigned char>());
}

void Map::updateNormalAndDistances(MapPointId id, const Rig& rig) {
  MapPoint& point = mapPoint(id);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Observation& o : point.observations) {
    const SE3 T_world_cam = keyFrame(o.keyframe).T_world_cam(rig.camera(static_cast<std::size_t>(o.camera)).T_imu_cam);
    sum += (point.position - T_world_cam.translation()).normalized();
  }
  point.normal = sum.normalized();
  const KeyFrame& reference = keyFrame(point.reference.keyframe);
  const CameraFeatures& features = reference.cameras[static_cast<std::size_t>(point.reference.camera)];
  const SE3 T_world_cam = reference.T_world_cam(rig.camera(static_cast<std::size_t>(point.reference.camera)).T_imu_cam);
  const double distance = (point.position - T_world_cam.translation()).norm();
  const int level = features.keypoints[static_cast<std::size_t>(point.reference.keypoint)].octave;
  point.max_distance = distance * features.pyramid.scale(level);
  point.min_distance = point.max_distance / features.pyramid.scale(features.pyramid.levels - 1);
}

std::vector<std::pair<KeyFrameId, int>> Map::covisibleKeyFrames(KeyFrameId id, int min_shared) const {
  std::map<KeyFrameId, std::set<MapPointId>> shared;
  for (const auto& camera : keyFrame(id).points) {
    for (const auto& point : camera) {
      if (!point) continue;
      for (const Observation& o : mapPoint(*point).observations) {
        if (o.keyframe != id) shared[o.keyframe].insert(*point);
      }
    }
  }
  std::vector<std::pair<KeyFrameId, int>> result;
  for (const auto& [other, points] : shared) {
    if (static_cast<int>(points.size()) >= min_shared) result.emplace_back(other, static_cast<int>(points.size()));
  }
  std::stable_sort(result.begin(), result.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return result;
}

const KeyFrame& Map::keyFrame(KeyFrameId id) const {
  const auto it = keyframes_.find(id);
  if (it == keyframes_.end()) fail(id_, "no keyframe " + std::to_string(id));
  return it->second;
}

KeyFrame& Map::keyFrame(KeyFrameId id) { return const_cast<KeyFrame&>(std::as_const(*this).keyFrame(id)); }

const MapPoint& Map::mapPoint(MapPointId id) const {
  const auto it = points_.find(id);
  if (it == points_.end()) fail(id_, "no map point " + std::to_string(id));
  return it->second;
}

MapPoint& Map::mapPoint(MapPointId id) { return const_cast<MapPoint&>(std::as_const(*this).mapPoint(id)); }

void Map::checkObservation(const Observation& o) const {
  const KeyFrame& keyframe = keyFrame(o.keyframe);
  if (o.camera < 0 || static_cast<std::size_t>(o.camera) >= keyframe.cameras.size() || o.keypoint < 0 ||
      static_cast<std::size_t>(o.keypoint) >= keyframe.cameras[static_cast<std::size_t>(o.camera)].size()) {
    fail(id_, describe(o) + " does not exist");
  }
}

std::optional<MapPointId>& Map::slot(const Observation& o) {
  return keyFrame(o.keyframe).points[static_cast<std::size_t>(o.camera)][static_cast<std::size_t>(o.keypoint)];
}

}  // namespace mvp
