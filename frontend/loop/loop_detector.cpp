#include "frontend/loop/loop_detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include <spdlog/spdlog.h>

#include "core/geometry/pose4dof.hpp"

namespace mvp {
namespace {

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

cv::Mat allDescriptors(const KeyFrame& keyframe) {
  std::vector<cv::Mat> rows;
  for (const CameraFeatures& camera : keyframe.cameras) {
    if (!camera.descriptors.empty()) rows.push_back(camera.descriptors);
  }
  cv::Mat all;
  if (!rows.empty()) cv::vconcat(rows, all);
  return all;
}

std::vector<MapPointId> regionPoints(const Map& map, const std::set<KeyFrameId>& region) {
  std::set<MapPointId> points;
  for (const KeyFrameId id : region) {
    for (const auto& camera : map.keyFrame(id).points) {
      for (const auto& point : camera) {
        if (point && map.hasMapPoint(*point)) points.insert(*point);
      }
    }
  }
  return {points.begin(), points.end()};
}

// How far `difference` (world to world) moves `position`.
double shiftAt(const SE3& difference, const Eigen::Vector3d& position) {
  return (difference.rotation() * position + difference.translation() - position).norm();
}

// "shift 0.42 m, yaw 1.3 deg, tilt 0.2 deg": a verified difference for the trace log.
std::string describe(const SE3& difference, const Eigen::Vector3d& position) {
  const YawTilt split = splitYawTilt(difference.rotation());
  return fmt::format("shift {:.2f} m, yaw {:.2f} deg, tilt {:.2f} deg", shiftAt(difference, position),
                     degrees(split.yaw), degrees(Eigen::AngleAxisd(split.tilt).angle()));
}

}  // namespace

std::vector<KeyFrameId> keyFrameRegion(const Map& map, KeyFrameId keyframe, int count) {
  std::vector<KeyFrameId> region{keyframe};
  for (const auto& [id, shared] : map.covisibleKeyFrames(keyframe)) {
    if (region.size() >= static_cast<std::size_t>(count)) break;
    region.push_back(id);
  }
  return region;
}

LoopDetectionParams LoopDetectionParams::fromConfig(const ConfigNode& node) {
  LoopDetectionParams p;
  p.min_age_s = node.getInRange<double>("min_age_s", p.min_age_s, 0.0, 1e6);
  p.max_candidates = node.getInRange<int>("max_candidates", p.max_candidates, 1, 100);
  p.consistent_queries = node.getInRange<int>("consistent_queries", p.consistent_queries, 1, 100);
  p.score_neighbours = node.getInRange<int>("score_neighbours", p.score_neighbours, 1, 1000);
  p.region_keyframes = node.getInRange<int>("region_keyframes", p.region_keyframes, 1, 1000);
  p.min_inliers = node.getInRange<int>("min_inliers", p.min_inliers, 3, 100000);
  p.max_tilt_deg = node.getInRange<double>("max_tilt_deg", p.max_tilt_deg, 0.0, 90.0);
  p.max_shift_m = node.getInRange<double>("max_shift_m", p.max_shift_m, 0.0, 1e4);
  p.max_yaw_deg = node.getInRange<double>("max_yaw_deg", p.max_yaw_deg, 0.0, 180.0);
  p.search_radius_m = node.getInRange<double>("search_radius_m", p.search_radius_m, 0.0, 1e6);
  p.consistency_m = node.getInRange<double>("consistency_m", p.consistency_m, 0.0, 100.0);
  p.consistency_deg = node.getInRange<double>("consistency_deg", p.consistency_deg, 0.0, 180.0);
  p.verification = RelocalizationParams::fromConfig(node.child("verification", true));
  return p;
}

LoopDetector::LoopDetector(std::shared_ptr<const OrbVocabulary> vocabulary, const LoopDetectionParams& params)
    : vocabulary_(std::move(vocabulary)), params_(params) {}

void LoopDetector::add(const KeyFrame& keyframe) {
  database_.add(keyframe.id, vocabulary_->transform(allDescriptors(keyframe)));
}

std::optional<DetectedLoop> LoopDetector::detect(const Map& map, KeyFrameId keyframe,
                                                 const std::vector<const Map*>& earlier, const Rig& rig,
                                                 const LocalMapTrackingParams& tracking) {
  if (!database_.contains(keyframe) || !map.hasKeyFrame(keyframe)) return std::nullopt;
  ++counts_.queries;
  const KeyFrame& query = map.keyFrame(keyframe);
  if (std::optional<DetectedLoop> confirmed = confirmPending(map, query, earlier, rig, tracking)) return confirmed;
  const BowVector& words = database_.bow(keyframe);
  std::set<KeyFrameId> neighbourhood{keyframe};
  double bar = 1.0;
  int scored = 0;
  for (const auto& [id, shared] : map.covisibleKeyFrames(keyframe)) {
    neighbourhood.insert(id);
    if (scored < params_.score_neighbours && database_.contains(id)) {
      bar = std::min(bar, OrbVocabulary::score(words, database_.bow(id)));
      ++scored;
    }
  }
  if (scored == 0) return std::nullopt;  // no surroundings to measure a revisit against
  // The map a database keyframe is in, among those searched (null: none of them).
  const auto home = [&](KeyFrameId id) -> const Map* {
    if (map.hasKeyFrame(id)) return &map;
    const auto found = std::find_if(earlier.begin(), earlier.end(), [&](const Map* m) { return m->hasKeyFrame(id); });
    return found == earlier.end() ? nullptr : *found;
  };
  const auto accept = [&](KeyFrameId id) {
    const Map* in = home(id);
    if (in != &map) return in != nullptr;  // another map: any of its places may be revisited
    const KeyFrame& candidate = map.keyFrame(id);
    const bool near = params_.search_radius_m <= 0.0 ||
                      (candidate.T_world_imu.translation() - query.T_world_imu.translation()).norm() <= params_.search_radius_m;
    return near && !neighbourhood.contains(id) && candidate.t <= query.t - params_.min_age_s;
  };
  // ORB-SLAM2's temporal consistency: a candidate is verified once its region was a candidate's region
  // (shared a keyframe with one) in the queries before, consistent_queries in a row.
  std::vector<ConsistentGroup> groups;
  std::vector<std::pair<PlaceCandidate, std::set<KeyFrameId>>> consistent;
  const std::vector<PlaceCandidate> candidates =
      database_.query(words, bar, static_cast<std::size_t>(params_.max_candidates), accept);
  spdlog::trace("loop: keyframe {} (t={:.2f}): {} candidates above {:.3f}, {} covisible keyframes (oldest {})", keyframe,
                query.t, candidates.size(), bar, neighbourhood.size() - 1, *neighbourhood.begin());
  for (const PlaceCandidate& candidate : candidates) {
    ++counts_.candidates;
    const std::vector<KeyFrameId> members = keyFrameRegion(*home(candidate.keyframe), candidate.keyframe,
                                                           params_.region_keyframes);
    std::set<KeyFrameId> region(members.begin(), members.end());
    int count = 1;
    for (const ConsistentGroup& earlier : groups_) {
      const bool shared = std::any_of(region.begin(), region.end(), [&](KeyFrameId id) { return earlier.keyframes.contains(id); });
      if (shared) count = std::max(count, earlier.count + 1);
    }
    spdlog::trace("loop:   candidate keyframe {} (score {:.3f}), {} queries in a row", candidate.keyframe,
                  candidate.score, count);
    groups.push_back({region, count});
    if (count >= params_.consistent_queries) consistent.emplace_back(candidate, std::move(region));
  }
  groups_ = std::move(groups);
  for (const auto& [candidate, keyframes] : consistent) {
    ++counts_.verifications;
    const Map& loop_map = *home(candidate.keyframe);
    const std::vector<MapPointId> region = regionPoints(loop_map, keyframes);
    std::size_t inliers = 0;
    const std::optional<SE3> by_loop = verify(loop_map, query, region, rig, tracking, &inliers);
    const SE3 difference = by_loop ? *by_loop * query.T_world_imu.inverse() : SE3();
    // Why a verification was refused, for the trace log (built only when it is on).
    const auto traceRefusal = [&](const std::string& detail) {
      if (!spdlog::should_log(spdlog::level::trace)) return;
      spdlog::trace("loop: keyframe {} (t={:.2f}) against keyframe {}: {} inliers, {}{}", keyframe, query.t,
                    candidate.keyframe, inliers, by_loop ? describe(difference, query.T_world_imu.translation()) : "no pose",
                    detail);
    };
    if (!by_loop || !plausible(difference, query.T_world_imu.translation(), &loop_map == &map)) {
      traceRefusal("");
      ++counts_.refused_geometry;
      continue;
    }
    std::size_t earlier_inliers = 0;
    const std::optional<SE3> earlier_by_loop =
        query.previous && map.hasKeyFrame(*query.previous)
            ? verify(loop_map, map.keyFrame(*query.previous), region, rig, tracking, &earlier_inliers)
            : std::nullopt;
    if (!earlier_by_loop) {
      traceRefusal(fmt::format("; the keyframe before: {} inliers, no pose (the keyframe after may confirm it)",
                               earlier_inliers));
      ++counts_.refused_consistency;
      if (!unconfirmed_) {
        unconfirmed_ = Unconfirmed{keyframe, candidate.keyframe, loop_map.id(), candidate.score, keyframes, difference};
      }
      continue;
    }
    const SE3 earlier_difference = *earlier_by_loop * map.keyFrame(*query.previous).T_world_imu.inverse();
    if (!agree(earlier_difference, difference, by_loop->translation())) {
      const SE3 between = earlier_difference * difference.inverse();
      const double yaw_apart = degrees(std::abs(Pose4Dof::fromSE3(between).yaw));
      traceRefusal(fmt::format("; the keyframe before disagrees by {:.2f} m and {:.2f} deg",
                               shiftAt(between, by_loop->translation()), yaw_apart));
      ++counts_.refused_consistency;
      continue;
    }
    ++counts_.verified;
    return DetectedLoop{keyframe, candidate.keyframe, loop_map.id(), candidate.score, inliers, *by_loop};
  }
  return std::nullopt;
}

std::optional<DetectedLoop> LoopDetector::confirmPending(const Map& map, const KeyFrame& query,
                                                         const std::vector<const Map*>& earlier, const Rig& rig,
                                                         const LocalMapTrackingParams& tracking) {
  const std::optional<Unconfirmed> pending = std::exchange(unconfirmed_, std::nullopt);
  if (!pending || query.previous != pending->query) return std::nullopt;
  const Map* loop_map = pending->map == map.id() ? &map : nullptr;
  for (const Map* m : earlier) {
    if (m->id() == pending->map) loop_map = m;
  }
  if (!loop_map) return std::nullopt;
  std::set<KeyFrameId> region = pending->region;
  std::erase_if(region, [&](KeyFrameId id) { return !loop_map->hasKeyFrame(id); });  // culled since
  if (region.empty()) return std::nullopt;
  // The candidate itself may be culled by now: a keyframe of its region stands in as the loop's end.
  const KeyFrameId place = loop_map->hasKeyFrame(pending->candidate) ? pending->candidate : *region.begin();
  std::size_t inliers = 0;
  const std::optional<SE3> by_loop = verify(*loop_map, query, regionPoints(*loop_map, region), rig, tracking, &inliers);
  if (!by_loop) return std::nullopt;
  const SE3 difference = *by_loop * query.T_world_imu.inverse();
  if (!plausible(difference, query.T_world_imu.translation(), loop_map == &map) ||
      !agree(pending->difference, difference, by_loop->translation())) {
    return std::nullopt;
  }
  ++counts_.verified;
  return DetectedLoop{query.id, place, pending->map, pending->score, inliers, *by_loop};
}

std::optional<SE3> LoopDetector::verify(const Map& map, const KeyFrame& query, const std::vector<MapPointId>& region,
                                        const Rig& rig, const LocalMapTrackingParams& tracking,
                                        std::size_t* inliers) const {
  const RelocalizationResult result = relocalize(map, region, query.cameras, rig, params_.verification, tracking);
  *inliers = result.tracked.inliers;
  if (!result.success || result.tracked.inliers < static_cast<std::size_t>(params_.min_inliers)) {
    spdlog::trace("loop: keyframe {} against {} points: {} ({} matches, {} RANSAC inliers, {} tracked)", query.id,
                  region.size(), result.success ? "too few tracked" : result.failure, result.matches,
                  result.ransac_inliers, result.tracked.inliers);
    return std::nullopt;
  }
  return result.tracked.T_world_imu;
}

bool LoopDetector::agree(const SE3& earlier, const SE3& later, const Eigen::Vector3d& position) const {
  const SE3 between = earlier * later.inverse();
  return degrees(std::abs(Pose4Dof::fromSE3(between).yaw)) <= params_.consistency_deg &&
         shiftAt(between, position) <= params_.consistency_m;
}

bool LoopDetector::plausible(const SE3& difference, const Eigen::Vector3d& position, bool bounded) const {
  const YawTilt split = splitYawTilt(difference.rotation());
  const double tilt = degrees(Eigen::AngleAxisd(split.tilt).angle());
  if (tilt > params_.max_tilt_deg) return false;
  return !bounded || (degrees(std::abs(split.yaw)) <= params_.max_yaw_deg && shiftAt(difference, position) <= params_.max_shift_m);
}

}  // namespace mvp
