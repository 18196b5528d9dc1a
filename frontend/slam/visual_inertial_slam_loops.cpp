// Loop closing in the SLAM (frontend/loop/ for the parts): local mapping detects and solves, tracking's
// thread writes back at its next frame, so the motion model's world poses move with the map in the same
// thread that uses them.
#include <algorithm>
#include <chrono>
#include <mutex>
#include <shared_mutex>

#include <spdlog/spdlog.h>

#include "factors/relative_4dof_factor.hpp"
#include "frontend/merging/inertial_map_merge.hpp"
#include "frontend/slam/visual_inertial_slam.hpp"

namespace mvp {

void VisualInertialSlam::detectLoop(Map& map, KeyFrameId keyframe) {
  const auto started = std::chrono::steady_clock::now();
  if (!map.hasKeyFrame(keyframe)) return;
  loop_detector_->add(map.keyFrame(keyframe));
  // A loop needs the map metric and gravity-aligned (its correction has 4 DoF), and one correction at a
  // time; a map about to be merged is left alone.
  const bool ready = inertial_initialized_ && !scale_from_seed_ && !seed_scale_unconfirmed_ && !merge_pending_ &&
                     !loop_pending_;
  if (ready) {
    LocalMapTrackingParams tracking = params_.tracking;
    tracking.min_inliers = params_.min_inliers_inertial;
    std::vector<MapId> earlier_ids;
    {
      const std::lock_guard lock(loop_mutex_);
      earlier_ids = earlier_maps_;
    }
    // Only merges, on tracking's thread with this one idle, write the earlier maps.
    std::vector<const Map*> earlier;
    std::vector<std::shared_lock<std::shared_mutex>> earlier_locks;
    for (const MapId id : earlier_ids) {
      earlier.push_back(&atlas_.map(id));
      earlier_locks.emplace_back(earlier.back()->mutex());
    }
    const std::optional<DetectedLoop> loop = loop_detector_->detect(map, keyframe, earlier, rig_, tracking);
    if (loop && loop->loop_map != map.id()) {
      const Map& into = atlas_.map(loop->loop_map);
      const LoopEdge edge{loop->loop, loop->current,
                          Relative4DofFactor::relativeOf(into.keyFrame(loop->loop).T_world_imu, loop->T_world_current_by_loop)};
      spdlog::debug("map {}: keyframe {} (t={:.2f}) is at keyframe {}'s place in map {} (score {:.3f}, {} inliers)",
                    map.id(), loop->current, map.keyFrame(loop->current).t, loop->loop, loop->loop_map, loop->score,
                    loop->inliers);
      {
        const std::lock_guard lock(loop_mutex_);
        pending_loop_ = PendingLoop{map.id(), edge, {}, loop->loop_map, loop->T_world_current_by_loop};
      }
      loop_pending_ = true;
    } else if (loop) {
      const LoopEdge edge{loop->loop, loop->current,
                          Relative4DofFactor::relativeOf(map.keyFrame(loop->loop).T_world_imu, loop->T_world_current_by_loop)};
      std::vector<LoopEdge> edges;
      {
        const std::lock_guard lock(loop_mutex_);
        edges = loop_edges_;
      }
      edges.push_back(edge);
      LoopSolution solution = solveLoopCorrection(map, edges, params_.loop_closing.correction);
      spdlog::debug("loop: keyframe {} (t={:.2f}) is at keyframe {}'s place (score {:.3f}, {} inliers); essential graph "
                    "of {} keyframes, cost {:.1f} -> {:.1f}",
                    loop->current, map.keyFrame(loop->current).t, loop->loop, loop->score, loop->inliers,
                    solution.after.size(), solution.initial_cost, solution.final_cost);
      {
        const std::lock_guard lock(loop_mutex_);
        pending_loop_ = PendingLoop{map.id(), edge, std::move(solution), std::nullopt, SE3()};
      }
      loop_pending_ = true;
    }
  }
  counters_.loop_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

void VisualInertialSlam::applyPendingLoop() {
  std::optional<PendingLoop> loop;
  {
    const std::lock_guard lock(loop_mutex_);
    loop = std::exchange(pending_loop_, std::nullopt);
    loop_pending_ = false;
  }
  if (!loop) return;
  if (loop->merge_into) {
    mergeByPlace(*loop);
    return;
  }
  Map& map = atlas_.activeMap();
  LoopWriteBack written;
  {
    const std::unique_lock lock(map.mutex());
    // A reset since, or the two keyframes culled: the solution is of a map that is no more.
    if (loop->map != map.id() || !map.hasKeyFrame(loop->edge.current) || !map.hasKeyFrame(loop->edge.loop)) {
      ++counters_.loops_dropped;
      return;
    }
    const SE3 before = map.keyFrame(loop->edge.current).T_world_imu;
    written = applyLoopSolution(map, loop->solution);
    ++map_moves_;
    const SE3& after = map.keyFrame(loop->edge.current).T_world_imu;
    counters_.loop_shifts_m.push_back((after.translation() - before.translation()).norm());
    counters_.loop_yaws_deg.push_back(Pose4Dof::fromSE3(after * before.inverse()).yaw * 180.0 / M_PI);

    fuseLoopSides(map, loop->edge);
  }
  {
    const std::lock_guard lock(loop_mutex_);
    loop_edges_.push_back(loop->edge);
  }
  for (auto* tracked : {&last_tracked_, &before_last_tracked_}) {
    if (*tracked) (*tracked)->second = written.newest_delta * (*tracked)->second;
  }
  ++counters_.loops_closed;
  if (params_.loop_closing.global_ba) global_ba_pending_ = true;
  spdlog::debug("loop closed: {} keyframes and {} points moved, {:.2f} m and {:.2f} deg at keyframe {}",
                written.keyframes_moved, written.points_moved, counters_.loop_shifts_m.back(),
                counters_.loop_yaws_deg.back(), loop->edge.current);
}

// The points the two sides mapped twice become one, so tracking holds the old map from here.
void VisualInertialSlam::fuseLoopSides(Map& map, const LoopEdge& edge) {
  if (!params_.fuse_points) return;
  const std::vector<KeyFrameId> loop_side = keyFrameRegion(map, edge.loop, params_.loop_closing.detection.region_keyframes);
  PointFusionParams fusion = params_.fusion;
  fusion.consistent_merges = params_.loop_closing.consistent_fusion;
  for (const KeyFrameId k : keyFrameRegion(map, edge.current, params_.loop_closing.fusion_keyframes + 1)) {
    const PointFusionCounts fused = fuseWithNeighbours(map, k, loop_side, rig_, fusion);
    counters_.points_fused += fused.merged;
    counters_.fusion_observations += fused.observations_added;
    counters_.fusions_refused += fused.refused_inconsistent;
    unpublished_merges_.insert(unpublished_merges_.end(), fused.merges.begin(), fused.merges.end());
  }
}

void VisualInertialSlam::mergeByPlace(const PendingLoop& merge) {
  drainMappingQueue();
  Map& map = atlas_.activeMap();
  bool earlier_kept = false;
  {
    const std::lock_guard lock(loop_mutex_);
    earlier_kept = std::find(earlier_maps_.begin(), earlier_maps_.end(), *merge.merge_into) != earlier_maps_.end();
  }
  // A reset since, or the current keyframe culled: the revisit is of a map that is no more.
  if (merge.map != map.id() || !earlier_kept || !map.hasKeyFrame(merge.edge.current)) {
    ++counters_.loops_dropped;
    return;
  }
  Map& earlier = atlas_.map(*merge.merge_into);
  const MapId merged_id = map.id();
  Pose4Dof transform;
  {
    const std::scoped_lock lock(map.mutex(), earlier.mutex());
    if (!earlier.hasKeyFrame(merge.edge.loop)) {
      ++counters_.loops_dropped;
      return;
    }
    // Both maps gravity-aligned (the detector refused a tilt): the yaw and shift that put the current
    // keyframe where the earlier map sees it; each map's own geometry is kept.
    transform = placeTransform(merge.T_earlier_current, map.keyFrame(merge.edge.current).T_world_imu);
    moveMapRigidly(map, transform);
    earlier.absorb(map);
    fuseLoopSides(earlier, merge.edge);
  }
  atlas_.setActiveMap(earlier.id());
  atlas_.eraseMap(merged_id);
  {
    const std::lock_guard lock(loop_mutex_);
    std::erase(earlier_maps_, earlier.id());
    loop_edges_.push_back(merge.edge);
  }
  for (auto* tracked : {&last_tracked_, &before_last_tracked_}) {
    if (*tracked) (*tracked)->second = applyCorrection(transform, (*tracked)->second);
  }
  ++map_moves_;
  map_frame_held_ = true;
  ++counters_.maps_merged_by_place;
  if (params_.loop_closing.global_ba) global_ba_pending_ = true;
  spdlog::debug("map {} merged into map {} at keyframe {}'s place: yaw {:.1f} deg, shift ({:.2f} {:.2f} {:.2f}) m",
                merged_id, earlier.id(), merge.edge.loop, transform.yaw * 180.0 / M_PI, transform.t.x(), transform.t.y(),
                transform.t.z());
}

nlohmann::json VisualInertialSlam::loopStatistics() const {
  if (!loop_detector_) return {{"enabled", false}};
  const LoopDetectionCounts& c = loop_detector_->counts();
  return {{"enabled", true},
          {"queries", c.queries},
          {"candidates", c.candidates},
          {"verifications", c.verifications},
          {"verified", c.verified},
          {"refused_geometry", c.refused_geometry},
          {"refused_consistency", c.refused_consistency},
          {"loops_closed", counters_.loops_closed},
          {"loops_dropped", counters_.loops_dropped},
          {"maps_merged", counters_.maps_merged_by_place},
          {"correction_shift_m", counters_.loop_shifts_m},
          {"correction_yaw_deg", counters_.loop_yaws_deg},
          {"time_s", counters_.loop_s}};
}

}  // namespace mvp
