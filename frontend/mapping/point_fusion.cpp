#include "frontend/mapping/point_fusion.hpp"

#include <algorithm>
#include <set>

namespace mvp {
namespace {

bool observedIn(const MapPoint& point, KeyFrameId keyframe, int camera) {
  return std::any_of(point.observations.begin(), point.observations.end(),
                     [&](const Observation& o) { return o.keyframe == keyframe && o.camera == camera; });
}

// Projects `points` into every camera of `target` and fuses what lands on a keypoint.
void fuseInto(Map& map, KeyFrameId target, const std::vector<MapPointId>& points, const Rig& rig,
              const PointFusionParams& params, PointFusionCounts& counts) {
  for (std::size_t c = 0; c < map.keyFrame(target).cameras.size() && c < rig.cameras.size(); ++c) {
    std::vector<MapPointId> candidates;
    std::vector<const MapPoint*> projected;
    for (const MapPointId id : points) {
      if (!map.hasMapPoint(id) || observedIn(map.mapPoint(id), target, static_cast<int>(c))) continue;
      candidates.push_back(id);
      projected.push_back(&map.mapPoint(id));
    }
    const KeyFrame& kf = map.keyFrame(target);
    const std::vector<ProjectionMatch> matches =
        matchByProjection(projected, kf.cameras[c], rig.cameras[c], kf.T_world_imu, params.matcher);
    for (const ProjectionMatch& m : matches) {
      const MapPointId point = candidates[m.point];
      // Earlier merges of this loop may have erased the point or given it an observation here.
      if (!map.hasMapPoint(point) || observedIn(map.mapPoint(point), target, static_cast<int>(c))) continue;
      const Observation here{target, static_cast<int>(c), m.keypoint};
      const std::optional<MapPointId> present = map.keyFrame(target).points[c][static_cast<std::size_t>(m.keypoint)];
      if (!present) {
        map.addObservation(point, here);
        map.updateDescriptor(point);
        map.updateNormalAndDistances(point, rig);
        ++counts.observations_added;
      } else if (*present != point) {
        // ORB-SLAM3 keeps the point with more observations.
        const bool keep_present = map.mapPoint(*present).observations.size() >= map.mapPoint(point).observations.size();
        const MapPointId from = keep_present ? point : *present, into = keep_present ? *present : point;
        map.replaceMapPoint(from, into, rig);
        counts.merges.emplace_back(from, into);
        ++counts.merged;
      }
    }
  }
}

std::vector<MapPointId> pointsOf(const KeyFrame& keyframe) {
  std::set<MapPointId> ids;
  for (const auto& camera : keyframe.points) {
    for (const auto& point : camera) {
      if (point) ids.insert(*point);
    }
  }
  return {ids.begin(), ids.end()};
}

}  // namespace

PointFusionParams PointFusionParams::fromConfig(const ConfigNode& node) {
  PointFusionParams p;
  p.matcher = ProjectionMatcherParams::fromConfig(node.child("matcher", true), p.matcher);
  return p;
}

PointFusionCounts fuseWithNeighbours(Map& map, KeyFrameId keyframe, const std::vector<KeyFrameId>& neighbours,
                                     const Rig& rig, const PointFusionParams& params) {
  PointFusionCounts counts;
  const std::vector<MapPointId> own = pointsOf(map.keyFrame(keyframe));
  for (const KeyFrameId n : neighbours) {
    if (n != keyframe && map.hasKeyFrame(n)) fuseInto(map, n, own, rig, params, counts);
  }
  std::set<MapPointId> theirs;
  for (const KeyFrameId n : neighbours) {
    if (n == keyframe || !map.hasKeyFrame(n)) continue;
    for (const MapPointId id : pointsOf(map.keyFrame(n))) theirs.insert(id);
  }
  fuseInto(map, keyframe, {theirs.begin(), theirs.end()}, rig, params, counts);
  return counts;
}

}  // namespace mvp
