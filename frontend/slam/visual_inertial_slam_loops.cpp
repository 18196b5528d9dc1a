// Loop closing in the SLAM (frontend/loop/ for the parts): local mapping detects and solves, tracking's
// thread writes back at its next frame, so the motion model's world poses move with the map in the same
// thread that uses them.
#include <chrono>
#include <mutex>

#include <spdlog/spdlog.h>

#include "factors/relative_4dof_factor.hpp"
#include "frontend/slam/visual_inertial_slam.hpp"

namespace mvp {

void VisualInertialSlam::detectLoop(Map& map, KeyFrameId keyframe) {
  const auto started = std::chrono::steady_clock::now();
  if (global_ba_pending_.exchange(false)) fullInertialBundleAdjustment(map);
  if (!map.hasKeyFrame(keyframe)) return;
  loop_detector_->add(map.keyFrame(keyframe));
  // A loop needs the map metric and gravity-aligned (its correction has 4 DoF), and one correction at a
  // time; a map about to be merged is left alone.
  const bool ready = inertial_initialized_ && !scale_from_seed_ && !seed_scale_unconfirmed_ && !merge_pending_ &&
                     !loop_pending_;
  if (ready) {
    LocalMapTrackingParams tracking = params_.tracking;
    tracking.min_inliers = params_.min_inliers_inertial;
    const std::optional<DetectedLoop> loop = loop_detector_->detect(map, keyframe, rig_, tracking);
    if (loop) {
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
        pending_loop_ = PendingLoop{map.id(), edge, std::move(solution)};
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

    // The points the two sides mapped twice become one, so tracking holds the old map from here.
    const std::vector<KeyFrameId> loop_side =
        keyFrameRegion(map, loop->edge.loop, params_.loop_closing.detection.region_keyframes);
    const std::vector<KeyFrameId> current_side =
        keyFrameRegion(map, loop->edge.current, params_.loop_closing.fusion_keyframes + 1);
    for (const KeyFrameId k : params_.fuse_points ? current_side : std::vector<KeyFrameId>{}) {
      const PointFusionCounts fused = fuseWithNeighbours(map, k, loop_side, rig_, params_.fusion);
      counters_.points_fused += fused.merged;
      counters_.fusion_observations += fused.observations_added;
      unpublished_merges_.insert(unpublished_merges_.end(), fused.merges.begin(), fused.merges.end());
    }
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
          {"correction_shift_m", counters_.loop_shifts_m},
          {"correction_yaw_deg", counters_.loop_yaws_deg},
          {"time_s", counters_.loop_s}};
}

}  // namespace mvp
