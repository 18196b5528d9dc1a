#include "frontend/mapping/point_fusion.hpp"

#include <algorithm>
#include <set>

namespace mvp {
namespace {

bool observedIn(const MapPoint& point, KeyFrameId keyframe, int camera) {
  return std::any_of(point.observations.begin(), point.observations.end(),
                     [&](const Observation& o) { return o.keyframe == keyframe && o.camera == camera; });
}

// Whether a landmark at `position` lands within `radius_px` (times the keypoint's scale) of every
// keypoint that observes `point`.
bool landsOnObservations(const Map& map, const Rig& rig, const Eigen::Vector3d& position, const MapPoint& point,
                         double radius_px) {
  return std::all_of(point.observations.begin(), point.observations.end(), [&](const Observation& o) {
    if (!map.hasKeyFrame(o.keyframe) || static_cast<std::size_t>(o.camera) >= rig.cameras.size()) return false;
    const KeyFrame& kf = map.keyFrame(o.keyframe);
    const RigCamera& camera = rig.cameras[static_cast<std::size_t>(o.camera)];
    const CameraFeatures& features = kf.cameras[static_cast<std::size_t>(o.camera)];
    const cv::KeyPoint& kp = features.keypoints[static_cast<std::size_t>(o.keypoint)];
    Eigen::Vector2d uv;
    if (!camera.model->project((kf.T_world_imu * camera.T_imu_cam).inverse() * position, &uv)) return false;
    return (uv - Eigen::Vector2d(kp.pt.x, kp.pt.y)).norm() <= radius_px * features.pyramid.scale(kp.octave);
  });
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
        // ORB-SLAM3 keeps the point with more observations; with consistent_merges, of the two only
        // one that the other's observers see where they saw theirs.
        const MapPoint& a = map.mapPoint(*present);
        const MapPoint& b = map.mapPoint(point);
        const double radius = params.matcher.radius_px;
        const bool present_fits = !params.consistent_merges || landsOnObservations(map, rig, a.position, b, radius);
        const bool point_fits = !params.consistent_merges || landsOnObservations(map, rig, b.position, a, radius);
        if (!present_fits && !point_fits) {
          ++counts.refused_inconsistent;
          continue;
        }
        const bool keep_present = present_fits && (!point_fits || a.observations.size() >= b.observations.size());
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
  p.consistent_merges = node.get<bool>("consistent_merges", p.consistent_merges);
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
