#include "semantics/wall_detector.hpp"

#include <spdlog/spdlog.h>

namespace mvp {

WallDetectorParams WallDetectorParams::fromConfig(const ConfigNode& node) {
  WallDetectorParams p;
  p.labels = PointLabelerParams::fromConfig(node.child("labels", true));
  p.fit = WallFitParams::fromConfig(node.child("fit", true));
  p.track = WallTrackParams::fromConfig(node.child("track", true));
  p.occlusion = WallOcclusionParams::fromConfig(node.child("occlusion", true));
  p.crossing = WallCrossingParams::fromConfig(node.child("crossing", true));
  p.photometric = WallPhotoParams::fromConfig(node.child("photometric", true));
  p.local_radius_m = node.getInRange<double>("local_radius_m", p.local_radius_m, 0.1, 1000.0);
  return p;
}

void WallDetector::observe(const std::vector<LabelledObservation>& observations) {
  for (const LabelledObservation& o : observations) {
    labeler_.observe(o.label, o.point_w, o.camera_w, o.viewing_normal_w, &labels_[o.point]);
  }
}

void WallDetector::mergePoints(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& merges) {
  if (!params_.labels.carry_over_fused) return;
  for (const auto& [from, into] : merges) {
    const auto it = labels_.find(from);
    if (it == labels_.end()) continue;
    const PointLabelState merged = it->second;
    labels_.erase(it);
    const auto kept = labels_.find(into);
    labels_[into] = kept == labels_.end() ? merged : labeler_.merge(kept->second, merged);
  }
}

bool WallDetector::isWallPoint(std::uint64_t point) const {
  const auto it = labels_.find(point);
  return it != labels_.end() && labeler_.isWall(it->second);
}

bool WallDetector::isOpenSpace(TrackedWall& wall, const std::vector<SightLine>& sight_lines, const PhotoView* view,
                               const std::vector<const PhotoView*>& recent) const {
  // Outside the window neither its tally nor its extent changes (a re-fit or a merge reopens it): the
  // last verdict stands.
  if (tracker_.keyframesSinceRefit(wall) > static_cast<std::uint64_t>(params_.occlusion.tally_window_keyframes)) {
    return wall.state == WallState::Rejected && !wall.crosses_stronger;
  }
  wall.sight_lines.add(tallySightLines(wall.plane, wall.p0, wall.p1, wall.z_min, wall.z_max, sight_lines, params_.occlusion));
  const WallPhotoParams& photo = params_.photometric;
  if (photo.enabled && photo.tracked_votes > 0 && view) {
    FittedWall segment;  // the tracked wall's extent; no fit behind it
    segment.plane = wall.plane;
    segment.p0 = wall.p0;
    segment.p1 = wall.p1;
    segment.z_min = wall.z_min;
    segment.z_max = wall.z_max;
    const std::string verdicts =
        photoStretches(segment, *view, photoPartners(segment, *view, recent, photo, params_.occlusion), photo, params_.occlusion);
    wall.sight_lines.add(photoVotes(wall.plane, wall.p0, wall.p1, verdicts, photo));
  }
  wall.stretches = stretchesOf(wall.plane, wall.p0, wall.p1, wall.sight_lines, params_.occlusion);
  return isSeenThroughOverKeyframes(wall.sight_lines, wall.stretches, params_.occlusion);
}

bool WallDetector::crossesAStrongerWall(TrackedWall& wall) const {
  wall.crosses_stronger = false;
  for (const TrackedWall& other : tracker_.walls()) {
    if (&other == &wall || other.state == WallState::Rejected) continue;
    const bool stronger = other.best_inliers > wall.best_inliers || (other.best_inliers == wall.best_inliers && other.id < wall.id);
    if (stronger && segmentsCross(wall.p0, wall.p1, other.p0, other.p1, params_.crossing)) {
      wall.crosses_stronger = true;
      break;
    }
  }
  return wall.crosses_stronger;
}

std::vector<FittedWall> WallDetector::photoChecked(std::vector<FittedWall> walls, const std::vector<Eigen::Vector3d>& points,
                                                   const WallFitParams& fit, const PhotoView& view,
                                                   const std::vector<const PhotoView*>& recent) {
  std::vector<FittedWall> kept;
  for (const FittedWall& wall : walls) {
    const std::vector<const PhotoView*> partners = photoPartners(wall, view, recent, params_.photometric, params_.occlusion);
    const std::string stretches = photoStretches(wall, view, partners, params_.photometric, params_.occlusion);
    spdlog::debug("photometric check, keyframe {}: fit ({:.2f}, {:.2f})-({:.2f}, {:.2f}), {} partners, stretches '{}'",
                  view.keyframe, wall.p0.x(), wall.p0.y(), wall.p1.x(), wall.p1.y(), partners.size(), stretches);
    if (stretches.empty()) {  // not judged: no view of it
      kept.push_back(wall);
      continue;
    }
    ++photo_judged_;
    std::vector<FittedWall> pieces = cutAtInconsistentStretches(wall, stretches, points, fit, params_.photometric);
    if (pieces.empty()) ++photo_dropped_;
    else if (pieces.size() > 1 || pieces.front().inliers.size() < wall.inliers.size()) ++photo_cut_;
    kept.insert(kept.end(), std::make_move_iterator(pieces.begin()), std::make_move_iterator(pieces.end()));
  }
  return kept;
}

std::vector<FittedWall> WallDetector::keyframe(std::uint64_t keyframe, const SE3& T_world_body,
                                               const Eigen::Vector3d& camera_w,
                                               const std::vector<MapPointPosition>& local_points,
                                               const std::vector<SightLine>& sight_lines, const PhotoView* view,
                                               const std::vector<const PhotoView*>& recent) {
  std::vector<Eigen::Vector3d> wall_points, viewing_directions;
  for (const MapPointPosition& p : local_points) {
    if ((p.position_w - camera_w).head<2>().norm() > params_.local_radius_m) continue;
    if (!isWallPoint(p.point)) continue;
    wall_points.push_back(p.position_w);
    viewing_directions.push_back(p.viewing_normal_w);
  }
  WallFitParams fit = params_.fit;
  fit.seed = params_.fit.seed + keyframe;  // deterministic per keyframe, not the same draws every time
  recent_sight_lines_.push_back(sight_lines);
  while (recent_sight_lines_.size() > static_cast<std::size_t>(params_.occlusion.gap_window_keyframes)) {
    recent_sight_lines_.pop_front();
  }
  const GapIsOpen gap_is_open = [&](const VerticalPlane& plane, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                    double z_min, double z_max) {
    std::size_t through = 0;
    for (const std::vector<SightLine>& lines : recent_sight_lines_) {
      through += linesThroughStretch(plane, from, to, z_min, z_max, lines, params_.occlusion);
    }
    return through >= static_cast<std::size_t>(params_.occlusion.min_through_gap);
  };
  std::vector<FittedWall> walls = fitVerticalWalls(wall_points, camera_w, fit, viewing_directions, gap_is_open);
  seen_through_ += std::erase_if(walls, [&](const FittedWall& w) { return isSeenThrough(w, sight_lines, params_.occlusion); });
  if (params_.photometric.enabled && params_.photometric.cut_fits && view) {
    walls = photoChecked(std::move(walls), wall_points, fit, *view, recent);
  }
  tracker_.update(keyframe, T_world_body, walls);
  const bool across_keyframes = params_.occlusion.enabled && params_.occlusion.across_keyframes;
  if (across_keyframes || params_.crossing.enabled) {
    open_space_ = crossing_ = 0;
    tracker_.judge([&](TrackedWall& wall) {
      const bool open = across_keyframes && isOpenSpace(wall, sight_lines, view, recent);
      const bool crosses = params_.crossing.enabled && crossesAStrongerWall(wall);
      open_space_ += open;
      crossing_ += crosses && !open;
      return open || crosses;
    });
  }
  if (across_keyframes) {
    doorways_ += tracker_.splitAtDoorways([&](const TrackedWall& wall) {
      return doorwayIn(wall.stretches, (wall.p1 - wall.p0).norm(), params_.occlusion);
    });
    trimmed_ += tracker_.trimEnds(
        [&](const TrackedWall& wall) { return openEnds(wall.stretches, (wall.p1 - wall.p0).norm(), params_.occlusion); },
        [&](const TrackedWall& wall) { return stretchesOf(wall.plane, wall.p0, wall.p1, wall.sight_lines, params_.occlusion); });
  }
  return walls;
}

}  // namespace mvp
