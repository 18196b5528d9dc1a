#include "frontend/slam/visual_inertial_slam.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <set>
#include <shared_mutex>
#include <thread>

#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/geometry/gravity.hpp"
#include "core/io/project_file.hpp"
#include "frontend/inertial/inertial_alignment.hpp"
#include "frontend/mapping/solve_followers.hpp"
#include "frontend/matching/projection_matcher.hpp"
#include "frontend/merging/inertial_map_merge.hpp"
#include "frontend/slam/plan_correction.hpp"
#include "frontend/slam/rest_bounded_dead_reckoning.hpp"

namespace mvp {
namespace {

// Keyframes sharing this many points are covisible neighbours in the published map view (ORB-SLAM3's
// covisibility-graph edge threshold).
constexpr int kCovisibilityMinShared = 15;

// A frame's tracked pose and the IMU's propagation from its keyframe's state just after the IMU
// initialization, a keyframe interval apart at most (0.25 s before it), each agree with the truth to a
// few centimetres; 10 cm apart, the tracked one is stale (a local BA changed the map's unit since it was
// tracked) or was tracked on a failing view.
constexpr double kMaxFrameImuDisagreement_m = 0.1;

cv::Mat grayscale(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat gray;
  cv::cvtColor(image, gray, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return gray;
}

}  // namespace

VisualInertialSlam::VisualInertialSlam(const Rig& rig, const VisualInertialSlamParams& params)
    : rig_(rig),
      params_(params),
      extractor_(params.extractor),
      preintegration_(PreintegrationParams::fromNoise(rig.imu, params.inertial.gravity_magnitude)) {
  if (params_.cameras.empty()) {
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) params_.cameras.push_back(static_cast<int>(c));
  }
  for (const int c : params_.cameras) {
    if (static_cast<std::size_t>(c) >= rig.cameras.size()) {
      throw Error("visual-inertial slam", "", "the rig has no camera " + std::to_string(c));
    }
  }
  if (std::find(params_.cameras.begin(), params_.cameras.end(), params_.initializer.camera) == params_.cameras.end()) {
    throw Error("visual-inertial slam", "", "the initializing camera " + std::to_string(params_.initializer.camera) +
                                                " is not among the cameras used");
  }
  if (params_.loop_closing.enabled) {
    loop_detector_ = std::make_unique<LoopDetector>(
        std::make_shared<const OrbVocabulary>(OrbVocabulary::load(findProjectFile(params_.loop_closing.vocabulary))),
        params_.loop_closing.detection);
  }
  atlas_.createMap();
  if (params_.mapping_thread) mapper_ = std::thread([this] { mappingLoop(); });
}

VisualInertialSlam::~VisualInertialSlam() {
  joinGlobalBundleAdjustment();
  if (!mapper_.joinable()) return;
  {
    const std::lock_guard lock(queue_mutex_);
    stop_mapping_ = true;
  }
  queue_changed_.notify_all();
  mapper_.join();
}

// Cameras are extracted concurrently when allowed: they are independent.
RigFrame VisualInertialSlam::extract(double t, const std::vector<cv::Mat>& images) const {
  RigFrame frame;
  frame.t = t;
  frame.cameras.resize(rig_.cameras.size());
  for (std::size_t c = 0; c < rig_.cameras.size(); ++c) frame.cameras[c].camera = static_cast<int>(c);
  std::vector<std::thread> workers;
  for (const int c : params_.cameras) {
    const std::size_t i = static_cast<std::size_t>(c);
    if (i >= images.size() || images[i].empty()) continue;
    const auto work = [&, i] { frame.cameras[i] = extractor_.extract(grayscale(images[i]), rig_.cameras[i], static_cast<int>(i)); };
    if (params_.parallel_extraction && workers.size() + 1 < params_.cameras.size()) {
      workers.emplace_back(work);
    } else {
      work();
    }
  }
  for (std::thread& w : workers) w.join();
  return frame;
}

void VisualInertialSlam::processFrame(double t, const std::vector<cv::Mat>& images) {
  rethrowMappingFailure();
  if (merge_pending_) mergeIntoLostMap();
  if (loop_pending_) applyPendingLoop();
  if (!first_frame_t_) first_frame_t_ = t;
  std::size_t index = 0;
  {
    const std::lock_guard lock(frames_mutex_);
    index = frames_.size();
    frames_.push_back({t, std::nullopt, SE3(), false});
  }
  ++counters_.frames;
  map_view_.reset();
  const auto started = std::chrono::steady_clock::now();
  RigFrame frame = extract(t, images);
  counters_.extraction_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!map_ready_) {
    const auto tracking = std::chrono::steady_clock::now();
    initializeMap(index, std::move(frame), images);
    counters_.tracking_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - tracking).count();
  } else {
    trackAndMap(index, frame);
  }
}

void VisualInertialSlam::setFrame(std::size_t index, const FramePose& pose) {
  const std::lock_guard lock(frames_mutex_);
  frames_[index] = pose;
}

// Tracking holds the map's lock over the whole frame, so the frame's pose, its reference keyframe and
// the map view are of one state of the map; local mapping's steps run between frames, its BA's solve
// alongside them.
void VisualInertialSlam::trackAndMap(std::size_t index, const RigFrame& frame) {
  Map& map = atlas_.activeMap();
  const auto started = std::chrono::steady_clock::now();
  TrackOutcome outcome;
  {
    const std::unique_lock lock(map.mutex());
    outcome = track(index, frame);
  }
  counters_.tracking_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (outcome.map_lost) {
    resetMap();
    return;
  }
  if (!outcome.keyframe) return;
  if (mapper_.joinable()) {
    const std::lock_guard lock(queue_mutex_);
    queue_.emplace_back(&map, *outcome.keyframe);
    queue_changed_.notify_all();
    return;
  }
  const SE3 before_mapping = map.keyFrame(*outcome.keyframe).T_world_imu;
  localMapping(map, *outcome.keyframe);
  if (!outcome.tracked) return;
  // The motion model follows the map: local BA (or the IMU initialization) moved the new keyframe, which
  // is the last tracked frame.
  const SE3 correction = map.keyFrame(*outcome.keyframe).T_world_imu * before_mapping.inverse();
  last_tracked_->second = map.keyFrame(*outcome.keyframe).T_world_imu;
  if (before_last_tracked_) before_last_tracked_->second = correction * before_last_tracked_->second;
  const std::shared_lock lock(map.mutex());
  recordKeyFrameView(map, *outcome.keyframe);
}

// Local mapping's own thread (threaded mode): keyframes in insertion order; a keyframe leaves the queue
// once mapped, so an empty queue means idle.
void VisualInertialSlam::mappingLoop() {
  std::unique_lock lock(queue_mutex_);
  while (true) {
    queue_changed_.wait(lock, [&] { return stop_mapping_ || !queue_.empty(); });
    if (stop_mapping_) return;
    const auto [map, keyframe] = queue_.front();
    lock.unlock();
    try {
      localMapping(*map, keyframe);
    } catch (...) {
      const std::lock_guard failure(queue_mutex_);
      mapping_failure_ = std::current_exception();
    }
    lock.lock();
    queue_.pop_front();
    queue_changed_.notify_all();
  }
}

// A merge that waits is done too: the final poses and a new loss both need the new map in the old one.
void VisualInertialSlam::waitForMapping() {
  drainMappingQueue();
  if (merge_pending_) mergeIntoLostMap();
  if (loop_pending_) applyPendingLoop();
}

// Local mapping idle (with it, no full BA can start) and the running full BA finished.
void VisualInertialSlam::drainMappingQueue() {
  std::unique_lock lock(queue_mutex_);
  queue_changed_.wait(lock, [&] { return queue_.empty() || stop_mapping_; });
  lock.unlock();
  joinGlobalBundleAdjustment();
  rethrowMappingFailure();
}

void VisualInertialSlam::rethrowMappingFailure() {
  std::exception_ptr failure;
  {
    const std::lock_guard lock(queue_mutex_);
    failure = std::exchange(mapping_failure_, nullptr);
  }
  if (failure) std::rethrow_exception(failure);
}

// Seeding first when configured (one frame suffices), then the pair strategies against a reference.
void VisualInertialSlam::initializeMap(std::size_t index, RigFrame frame, const std::vector<cv::Mat>& images) {
  const auto keep = [&](RigFrame f, std::size_t i) {
    if (premap_.size() >= static_cast<std::size_t>(params_.max_premap_frames)) premap_.erase(premap_.begin());
    premap_.push_back({i, std::move(f)});
  };
  // A reference without enough features to triangulate a map from (a dark frame) is replaced at once.
  const auto usable = [&](const RigFrame& f) {
    return f.cameras[static_cast<std::size_t>(params_.initializer.camera)].size() >=
           static_cast<std::size_t>(params_.initializer.two_view.min_triangulated);
  };
  const bool seed = params_.initializer.seed_across_cameras && (params_.seeding.after_loss || counters_.map_resets == 0);
  if (seed && usable(frame) && seedMap(index, frame, images)) return;
  if (!init_reference_ || frame.t - init_reference_->frame.t > params_.init_window_s || !usable(init_reference_->frame)) {
    init_reference_ = PendingFrame{index, frame};
    keep(std::move(frame), index);
    return;
  }
  const RigFrame& a = init_reference_->frame;
  const ImuBias no_bias;
  const Eigen::Matrix3d dR = imu_.preintegrate(a.t, frame.t, no_bias, preintegration_)->result().dR;
  Map& map = atlas_.activeMap();
  MonocularMapInitResult result;
  {
    const std::unique_lock lock(map.mutex());
    result = initializeMonocularMap(map, a, frame, rig_, dR, levelledPose(a.t), params_.initializer);
    if (result.success) map.keyFrame(result.second).preintegration = imu_.preintegrate(a.t, frame.t, no_bias, preintegration_);
  }
  if (!result.success) {
    spdlog::trace("no map at t={:.2f} s against {:.2f} s: {}", frame.t, a.t, result.failure);
    keep(std::move(frame), index);
    return;
  }
  spdlog::debug("map initialized at t={:.2f} s by {}: {} points from {} matches, {:.2f} deg parallax after the gyro",
                frame.t, strategyName(result.strategy), result.points, result.matches, result.parallax_after_gyro_deg);
  if (counters_.initializer.empty()) counters_.initializer = strategyName(result.strategy);
  const std::size_t reference_index = init_reference_->index;
  std::erase_if(premap_, [&](const PendingFrame& p) { return p.index == reference_index; });
  init_reference_.reset();
  startMapAt(reference_index, a.t, result.first, index, frame.t, result.second, result.points);
}

bool VisualInertialSlam::seedMap(std::size_t index, const RigFrame& frame, const std::vector<cv::Mat>& images) {
  if (params_.seeding.max_accel_stddev > 0.0) {
    // Until the IMU covers the window, whether the rig walks is not known: the first frames wait.
    const double t0 = frame.t - params_.seeding.still_window_s;
    if (!imu_.covers(t0, frame.t)) return false;
    const std::optional<double> spread = imu_.specificForceSpread(t0, frame.t);
    if (!spread || *spread > params_.seeding.max_accel_stddev) {
      ++counters_.seeding_skipped_moving;
      return false;
    }
  }
  ++counters_.seeding_attempts;
  std::vector<cv::Mat> grey;
  for (const cv::Mat& image : images) grey.push_back(image.empty() ? image : grayscale(image));
  Map& map = atlas_.activeMap();
  std::erase_if(seed_pool_, [&](const BandRange& r) { return r.t < frame.t - params_.seeding.pool_window_s; });
  SeededMapResult result;
  {
    const std::unique_lock lock(map.mutex());
    result = seedMapFromOneFrame(map, frame, grey, rig_, levelledPose(frame.t), params_.seeding, &seed_band_masks_, seed_pool_);
  }
  seed_pool_ = result.success ? std::vector<BandRange>{} : mergeBandRanges(seed_pool_, result.ranges, params_.seeding.pool_merge_px);
  // The most seen over the attempts: how far from seeding a rig whose band is too thin came.
  counters_.seed_band_features = std::max(counters_.seed_band_features, result.band_features);
  counters_.seed_matches = std::max(counters_.seed_matches, result.matches);
  counters_.seed_corner_matches = std::max(counters_.seed_corner_matches, result.corner_matches);
  if (!result.success) {
    spdlog::trace("no seeding at t={:.2f} s: {}", frame.t, result.failure);
    return false;
  }
  spdlog::debug("map seeded at t={:.2f} s: {} cross-camera matches ({} of band corners, {} of earlier frames) of {} band "
                "features, median range {:.2f} m, {} points",
                frame.t, result.matches, result.corner_matches, result.pooled, result.band_features, result.median_range_m,
                result.points);
  if (counters_.initializer.empty()) counters_.initializer = "cross_camera_seed";
  ++counters_.seeded_maps;
  counters_.seed_median_range_m = result.median_range_m;
  counters_.seed_pooled_matches = result.pooled;
  scale_from_seed_ = true;
  seed_unmeasured_ = {result.unmeasured.begin(), result.unmeasured.end()};
  init_reference_.reset();
  startMapAt(index, frame.t, result.keyframe, index, frame.t, result.keyframe, result.points);
  return true;
}

SE3 VisualInertialSlam::levelledPose(double t) const {
  Eigen::Vector3d accel, gyro;
  return SE3(imu_.mean(t - 0.05, t + 0.05, &accel, &gyro) ? gravityAlignedRotation(accel) : Eigen::Matrix3d::Identity(),
             Eigen::Vector3d::Zero());
}

// The map's first keyframe `first` (of frame first_index) and its latest `last` (of the current frame):
// both frames get their poses, the motion model starts from them, the frames before are tracked.
void VisualInertialSlam::startMapAt(std::size_t first_index, double first_t, KeyFrameId first, std::size_t last_index,
                                    double last_t, KeyFrameId last, std::size_t points) {
  Map& map = atlas_.activeMap();
  map_ready_ = true;
  setFrame(first_index, {first_t, first, SE3(), true});
  setFrame(last_index, {last_t, last, SE3(), true});
  last_keyframe_ = last;
  last_keyframe_tracked_ = points;
  counters_.keyframes += first == last ? 1 : 2;
  before_last_tracked_ = std::make_pair(first_t, map.keyFrame(first).T_world_imu);
  last_tracked_ = std::make_pair(last_t, map.keyFrame(last).T_world_imu);
  trackPremapFrames(map);
}

// Frames seen before the map existed (standing still, or too little parallax) are tracked against it
// now, outward in time from the first keyframe: each is predicted from the nearest frame tracked before
// it on its side, turned by the gyro and moved on at that frame's velocity. So a walk before the map is
// followed back to where it started; predicted at the first keyframe's place, as before, its frames were
// lost, and one of them could hold the init_pose anchor. A frame that cannot be tracked keeps the nearest
// tracked frame's position with the gyro's rotation.
void VisualInertialSlam::trackPremapFrames(Map& map) {
  const KeyFrameId first_id = map.keyFrames().begin()->first;
  const KeyFrame& first = map.keyFrame(first_id);
  std::vector<MapPointId> points;
  for (const auto& [id, point] : map.mapPoints()) points.push_back(id);
  const ImuBias no_bias;
  const auto gyroRotation = [&](double from_t, double to_t) -> Eigen::Matrix3d {  // body at from_t -> at to_t
    const double t0 = std::min(from_t, to_t), t1 = std::max(from_t, to_t);
    if (t1 <= t0 || !imu_.covers(t0, t1)) return Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d d = imu_.preintegrate(t0, t1, no_bias, preintegration_)->result().dR;
    return to_t > from_t ? d : Eigen::Matrix3d(d.transpose());
  };
  std::vector<PendingFrame*> before, after;
  for (PendingFrame& pending : premap_) (pending.frame.t < first.t ? before : after).push_back(&pending);
  std::sort(before.begin(), before.end(), [](const PendingFrame* a, const PendingFrame* b) { return a->frame.t > b->frame.t; });
  std::sort(after.begin(), after.end(), [](const PendingFrame* a, const PendingFrame* b) { return a->frame.t < b->frame.t; });
  std::vector<PendingFrame> untracked;
  for (const std::vector<PendingFrame*>* side : {&before, &after}) {
    std::vector<std::pair<double, SE3>> tracked_chain = {{first.t, first.T_world_imu}};
    for (PendingFrame* pending : *side) {
      const double t = pending->frame.t;
      const auto& [t_a, T_a] = tracked_chain.back();
      const SE3 turned = T_a * SE3(gyroRotation(t_a, t), Eigen::Vector3d::Zero());
      SE3 predicted = turned;
      if (tracked_chain.size() > 1) {
        const auto& [t_b, T_b] = tracked_chain[tracked_chain.size() - 2];
        const Eigen::Vector3d velocity = (T_a.translation() - T_b.translation()) / (t_a - t_b);
        predicted = SE3(turned.rotation(), T_a.translation() + velocity * (t - t_a));
      }
      LocalMapTrackingResult tracked;
      {
        const std::shared_lock lock(map.mutex());
        tracked = trackLocalMap(map, points, pending->frame.cameras, rig_, predicted, params_.tracking);
      }
      const SE3 pose = tracked.tracked ? tracked.T_world_imu : turned;
      if (tracked.tracked) {
        tracked_chain.emplace_back(t, pose);
        ++counters_.premap_tracked;
      }
      setFrame(pending->index, {t, first_id, first.T_world_imu.inverse() * pose, tracked.tracked});
      if (!tracked.tracked) untracked.push_back(std::move(*pending));  // premap_ is cleared below
    }
  }
  premap_.clear();
  const std::lock_guard lock(premap_mutex_);
  untracked_premap_ = std::move(untracked);
}

// The frames before the map that could not be tracked held the nearest tracked frame's position: the
// map's scale and velocity were unknown. With the IMU initialized (under the map's lock) each is
// dead-reckoned from the first keyframe's state, bounded by the rest the walk began from, and tracked
// against the whole map from there. A map built late in a walk (a short baseline, few points) sees
// little of where the walk began, so most keep the dead-reckoned pose. (Predicting from the last frame
// tracked, by the dead reckoning's motion since, re-tracked no more and placed worse: tour_floor_EG
// seed 2, APE 2D 0.21 against 0.10 m.)
void VisualInertialSlam::relocatePremapFrames(Map& map) {
  std::vector<PendingFrame> frames;
  {
    const std::lock_guard lock(premap_mutex_);
    frames = std::exchange(untracked_premap_, {});
  }
  if (frames.empty()) return;
  const KeyFrame& first = map.keyFrames().begin()->second;
  double earliest_t = first.t;
  for (const PendingFrame& pending : frames) earliest_t = std::min(earliest_t, pending.frame.t);
  const RestBoundedDeadReckoning dead_reckoning(imu_, first.navState(), first.bias, preintegration_, earliest_t);
  if (dead_reckoning.restEnd()) spdlog::debug("the walk before the map began from rest at t={:.2f} s", *dead_reckoning.restEnd());
  std::vector<MapPointId> points;
  for (const auto& [id, point] : map.mapPoints()) points.push_back(id);
  for (const PendingFrame& pending : frames) {
    const std::optional<SE3> predicted = dead_reckoning.poseAt(pending.frame.t);
    if (!predicted) continue;
    const LocalMapTrackingResult tracked = trackLocalMap(map, points, pending.frame.cameras, rig_, *predicted, params_.tracking);
    const SE3 pose = tracked.tracked ? tracked.T_world_imu : *predicted;
    setFrame(pending.index, {pending.frame.t, first.id, first.T_world_imu.inverse() * pose, tracked.tracked});
    ++counters_.premap_relocated;
    if (tracked.tracked) ++counters_.premap_retracked;
  }
}

VisualInertialSlam::Prediction VisualInertialSlam::predictPose(double t) const {
  const Map& map = atlas_.activeMap();
  if (inertial_initialized_) {
    const KeyFrame& kf = map.keyFrame(*last_keyframe_);
    if (t > kf.t && imu_.covers(kf.t, t)) {
      const NavState state = kf.navState();
      const auto preintegrated = imu_.preintegrate(kf.t, t, kf.bias, preintegration_);
      const SE3 pose = preintegrated->predict(state, kf.bias).pose();
      // The preintegration's own noise plus what it does not hold: the keyframe's pose and velocity.
      const Eigen::Matrix<double, 9, 9>& cov = preintegrated->result().covariance;
      const double dt = t - kf.t;
      PosePrior prior{pose,
                      std::sqrt(cov.block<3, 3>(0, 0).trace() / 3.0) + params_.prior_rotation_floor_rad,
                      std::sqrt(cov.block<3, 3>(6, 6).trace() / 3.0) + params_.prior_translation_floor_m +
                          params_.prior_velocity_sigma * dt};
      return {pose, prior};
    }
    return {kf.T_world_imu, std::nullopt};
  }
  const auto& [t1, T1] = *last_tracked_;
  Eigen::Matrix3d dR = Eigen::Matrix3d::Identity();
  if (t > t1 && imu_.covers(t1, t)) dR = imu_.preintegrate(t1, t, ImuBias(), preintegration_)->result().dR;
  Eigen::Vector3d p = T1.translation();
  if (before_last_tracked_ && t1 > before_last_tracked_->first) {
    const auto& [t0, T0] = *before_last_tracked_;
    p += (T1.translation() - T0.translation()) * ((t - t1) / (t1 - t0));
  }
  return {SE3(T1.rotation() * dR, p), std::nullopt};
}

std::vector<MapPointId> VisualInertialSlam::pointsNear(const Map& map, const Eigen::Vector3d& position, double radius_m) const {
  std::set<MapPointId> points;
  for (const auto& [id, kf] : map.keyFrames()) {
    if ((kf.T_world_imu.translation() - position).norm() > radius_m) continue;
    for (const auto& camera : kf.points) {
      for (const auto& point : camera) {
        if (point && map.hasMapPoint(*point)) points.insert(*point);
      }
    }
  }
  return {points.begin(), points.end()};
}

std::vector<MapPointId> VisualInertialSlam::localPoints(const Map& map) const {
  std::set<KeyFrameId> keyframes{*last_keyframe_};
  for (const auto& [id, shared] : map.covisibleKeyFrames(*last_keyframe_)) {
    if (keyframes.size() > static_cast<std::size_t>(params_.local_keyframes)) break;
    keyframes.insert(id);
  }
  // The last few keyframes in time too: after a turn the covisible ones may all lie behind.
  std::optional<KeyFrameId> k = map.keyFrame(*last_keyframe_).previous;
  for (int n = 0; n < 5 && k && map.hasKeyFrame(*k); ++n, k = map.keyFrame(*k).previous) keyframes.insert(*k);
  std::set<MapPointId> points;
  for (const KeyFrameId id : keyframes) {
    for (const auto& camera : map.keyFrame(id).points) {
      for (const auto& point : camera) {
        if (point) points.insert(*point);
      }
    }
  }
  return {points.begin(), points.end()};
}

VisualInertialSlam::TrackOutcome VisualInertialSlam::track(std::size_t index, const RigFrame& frame) {
  Map& map = atlas_.activeMap();
  const Prediction prediction = predictPose(frame.t);
  const SE3& predicted = prediction.pose;
  std::vector<MapPointId> local;
  LocalMapTrackingResult tracked;
  {
    local = localPoints(map);
    LocalMapTrackingParams tracking = params_.tracking;
    if (inertial_initialized_) tracking.min_inliers = params_.min_inliers_inertial;
    tracked = trackLocalMap(map, local, frame.cameras, rig_, predicted, tracking,
                            params_.inertial_tracking_prior ? prediction.prior : std::nullopt);
    if (!tracked.tracked && params_.relocalize &&
        frame.t - last_relocalization_attempt_ >= params_.relocalization_interval_s) {
      last_relocalization_attempt_ = frame.t;
      ++counters_.relocalization_attempts;
      std::vector<MapPointId> candidates = pointsNear(map, predicted.translation(), params_.relocalization_radius_m);
      RelocalizationResult relocalized =
          relocalize(map, candidates, frame.cameras, rig_, params_.relocalization, tracking);
      spdlog::debug("relocalization at t={:.2f}: {} candidates, {} matches, {} RANSAC inliers: {}", frame.t,
                    candidates.size(), relocalized.matches, relocalized.ransac_inliers,
                    relocalized.success ? "found" : relocalized.failure);
      if (relocalized.success) {
        ++counters_.relocalized;
        tracked = std::move(relocalized.tracked);
        local = std::move(candidates);
      }
    }
  }
  const KeyFrame& reference = map.keyFrame(*last_keyframe_);
  spdlog::trace("frame t={:.3f}: {} local points, {} matches, {} inliers, p=({:.2f} {:.2f} {:.2f}) predicted ({:.2f} {:.2f} {:.2f})",
                frame.t, local.size(), tracked.matches, tracked.inliers, tracked.T_world_imu.translation().x(),
                tracked.T_world_imu.translation().y(), tracked.T_world_imu.translation().z(), predicted.translation().x(),
                predicted.translation().y(), predicted.translation().z());
  if (!tracked.tracked) {
    ++counters_.lost;
    const double lost_for = frame.t - (last_tracked_ ? last_tracked_->first : reference.t);
    if (lost_for > (inertial_initialized_ ? params_.max_lost_s : params_.max_lost_before_imu_s)) {
      return {std::nullopt, false, true};
    }
    if (!inertial_initialized_) return {};
    setFrame(index, {frame.t, *last_keyframe_, reference.T_world_imu.inverse() * predicted, false});
    ++counters_.imu_propagated;
    // Carried by the IMU, the rig still makes keyframes: their points, triangulated with the IMU's
    // baselines, are what tracking finds again after a view without enough map.
    if (frame.t - reference.t < params_.lost_keyframe_interval_s) return {};
    LocalMapTrackingResult carried;
    carried.T_world_imu = predicted;
    for (const CameraFeatures& camera : frame.cameras) carried.points.emplace_back(camera.size());
    const KeyFrameId keyframe = insertKeyFrame(map, frame, carried);
    ++counters_.keyframes_while_lost;
    setFrame(index, {frame.t, keyframe, SE3(), false});
    return {keyframe, false, false};
  }
  ++counters_.tracked;
  setFrame(index, {frame.t, *last_keyframe_, reference.T_world_imu.inverse() * tracked.T_world_imu, true});
  {
    // Tracking statistics for point culling: visible = projects into a camera's image at the pose.
    const SE3 T_imu_world = tracked.T_world_imu.inverse();
    for (const MapPointId id : local) {
      if (!map.hasMapPoint(id)) continue;
      MapPoint& point = map.mapPoint(id);
      for (const int c : params_.cameras) {
        const RigCamera& camera = rig_.cameras[static_cast<std::size_t>(c)];
        Eigen::Vector2d uv;
        if (projectIntoCamera(camera, camera.T_imu_cam.inverse() * T_imu_world, point.position, &uv)) {
          ++point.visible;
          break;
        }
      }
    }
    for (const auto& camera : tracked.points) {
      for (const auto& point : camera) {
        if (point && map.hasMapPoint(*point)) ++map.mapPoint(*point).found;
      }
    }
  }
  before_last_tracked_ = last_tracked_;
  last_tracked_ = std::make_pair(frame.t, tracked.T_world_imu);
  recordMapView(map, frame, tracked);
  if (!needKeyFrame(frame.t, tracked.inliers)) return {};
  const KeyFrameId keyframe = insertKeyFrame(map, frame, tracked);
  setFrame(index, {frame.t, keyframe, SE3(), true});
  // Threaded, the keyframe is mapped later: its view carries the local map as it is now.
  if (mapper_.joinable()) recordKeyFrameView(map, keyframe);
  return {keyframe, true, false};
}

// Followers (walls, plan) get a map once its metric scale is the IMU's measurement: not a seeded map
// whose scale is still a guess (the plan's corrections would then hold it at the wrong scale), nor a
// map about to be merged into a lost one (they would start over on it).
bool VisualInertialSlam::viewsInertial() const {
  return inertial_initialized_ && !merge_pending_ && !scale_from_seed_ && !seed_scale_unconfirmed_;
}

// The scale will not change any more: the IMU's refinements (VIBA 1 and 2) are done, or the map is held
// in a merged map's frame, which keeps its scale. A plan correction before that would hold the map at a
// scale the refinements were still to correct (a plan-anchored map is not rescaled).
bool VisualInertialSlam::scaleSettled() const {
  return viewsInertial() && (refinements_done_ >= params_.inertial_refine_after_s.size() || map_frame_held_);
}

void VisualInertialSlam::recordMapView(const Map& map, const RigFrame& frame, const LocalMapTrackingResult& tracked) {
  auto view = std::make_shared<MapViewMessage>();
  view->t = frame.t;
  view->map = map.id();
  view->inertial = viewsInertial();
  view->scale_settled = scaleSettled();
  view->map_scale = map_scale_;
  view->T_world_imu = tracked.T_world_imu;
  view->merged_points = std::exchange(unpublished_merges_, {});
  for (std::size_t c = 0; c < tracked.points.size(); ++c) {
    for (std::size_t k = 0; k < tracked.points[c].size(); ++k) {
      const auto& id = tracked.points[c][k];
      if (!id || !map.hasMapPoint(*id) || seed_unmeasured_.contains(*id)) continue;
      const MapPoint& point = map.mapPoint(*id);
      const cv::Point2f& pixel = frame.cameras[c].keypoints[k].pt;
      view->observations.push_back({*id, static_cast<int>(c), Eigen::Vector2d(pixel.x, pixel.y), point.position, point.normal});
    }
  }
  map_view_ = std::move(view);
}

void VisualInertialSlam::recordKeyFrameView(const Map& map, KeyFrameId keyframe) {
  // Local mapping may have started a new map (the IMU initialization failing for good) or the frame
  // may have been made a keyframe while lost: no tracked view to extend then.
  if (!map_view_ || map_view_->map != atlas_.activeMap().id()) return;
  if (!map.hasKeyFrame(keyframe)) return;
  map_view_->keyframe = keyframe;
  map_view_->inertial = viewsInertial();
  map_view_->scale_settled = scaleSettled();
  map_view_->T_world_keyframe = map.keyFrame(keyframe).T_world_imu;
  map_view_->loops_closed = counters_.loops_closed;
  map_view_->map_scale = map_scale_;
  const Eigen::Vector3d& position = map.keyFrame(keyframe).T_world_imu.translation();
  for (const MapPointId id : params_.map_view_radius_m > 0.0 ? pointsNear(map, position, params_.map_view_radius_m)
                                                              : localPoints(map)) {
    if (!map.hasMapPoint(id) || seed_unmeasured_.contains(id)) continue;
    const MapPoint& point = map.mapPoint(id);
    map_view_->local_points.push_back({id, point.position, point.normal});
  }
  for (const auto& [id, kf] : map.keyFrames()) map_view_->keyframe_poses.emplace_back(id, kf.T_world_imu);
  for (const auto& [id, shared] : map.covisibleKeyFrames(keyframe, kCovisibilityMinShared)) map_view_->covisible.push_back(id);
}

void VisualInertialSlam::applyPlanCorrection(const PlanCorrectionMessage& correction) {
  Map& map = atlas_.activeMap();
  PlanCorrectionSummary applied;
  {
    const std::unique_lock lock(map.mutex());
    applied = mvp::applyPlanCorrection(map, correction);
    if (applied.newest_delta) ++map_moves_;
  }
  if (!applied.newest_delta) {
    ++counters_.plan_corrections_ignored;
    return;
  }
  // The motion model's last frames are world poses outside the map: they follow the newest keyframe.
  for (auto* tracked : {&last_tracked_, &before_last_tracked_}) {
    if (*tracked) (*tracked)->second = *applied.newest_delta * (*tracked)->second;
  }
  ++counters_.plan_corrections;
  counters_.plan_keyframes_moved += applied.keyframes_moved;
  spdlog::debug("plan correction: {} keyframes, {} points moved, {} priors", applied.keyframes_moved,
                applied.points_moved, applied.priors_set);
}

bool VisualInertialSlam::needKeyFrame(double t, std::size_t inliers) const {
  const double since = t - atlas_.activeMap().keyFrame(*last_keyframe_).t;
  if (since < params_.keyframe_min_interval_s) return false;
  if (mapper_.joinable()) {
    // ORB-SLAM3's "local mapping accepts keyframes": none while one still waits for the mapper.
    const std::lock_guard lock(queue_mutex_);
    if (queue_.size() > 1) return false;
  }
  const double max_interval = inertial_initialized_ || params_.keyframe_interval_before_imu_s <= 0.0
                                  ? params_.keyframe_max_interval_s
                                  : params_.keyframe_interval_before_imu_s;
  return since >= max_interval ||
         static_cast<double>(inliers) < params_.keyframe_tracked_ratio * static_cast<double>(last_keyframe_tracked_);
}

KeyFrameId VisualInertialSlam::insertKeyFrame(Map& map, const RigFrame& frame, const LocalMapTrackingResult& tracked) {
  const KeyFrame& last = map.keyFrame(*last_keyframe_);
  KeyFrame kf;
  kf.t = frame.t;
  kf.T_world_imu = tracked.T_world_imu;
  kf.bias = last.bias;
  kf.cameras = frame.cameras;
  kf.previous = last.id;
  kf.preintegration = imu_.preintegrate(last.t, frame.t, last.bias, preintegration_);
  kf.velocity = inertial_initialized_ ? kf.preintegration->predict(last.navState(), last.bias).v_world
                                      : Eigen::Vector3d((tracked.T_world_imu.translation() - last.T_world_imu.translation()) /
                                                        (frame.t - last.t));
  const KeyFrameId id = map.addKeyFrame(std::move(kf));
  for (std::size_t c = 0; c < tracked.points.size(); ++c) {
    for (std::size_t k = 0; k < tracked.points[c].size(); ++k) {
      const auto& point = tracked.points[c][k];
      if (!point || !map.hasMapPoint(*point)) continue;
      const auto& observations = map.mapPoint(*point).observations;
      const bool seen_here = std::any_of(observations.begin(), observations.end(), [&](const Observation& o) {
        return o.keyframe == id && o.camera == static_cast<int>(c);
      });
      if (!seen_here) map.addObservation(*point, {id, static_cast<int>(c), static_cast<int>(k)});
    }
  }
  last_keyframe_ = id;
  last_keyframe_tracked_ = tracked.inliers;
  ++counters_.keyframes;
  return id;
}

// Three steps, each under the map's lock (tracking's frames run between them): new points, culling
// and fusion; local BA (and the full BA a loop asked for), which reads the map, solves holding no lock
// and writes back, dropping its solution when a plan correction or a loop moved the map meanwhile; the
// IMU initialization or refinement, keyframe culling and the loop step.
void VisualInertialSlam::localMapping(Map& map, KeyFrameId keyframe) {
  const auto started = std::chrono::steady_clock::now();
  struct AddTime {
    std::chrono::steady_clock::time_point started;
    double* total;
    ~AddTime() { *total += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); }
  } add_time{started, &counters_.mapping_s};
  {
    const std::unique_lock lock(map.mutex());
    const MapPointId before = map.mapPoints().empty() ? 0 : map.mapPoints().rbegin()->first + 1;
    std::set<KeyFrameId> neighbours;
    for (const auto& [id, shared] : map.covisibleKeyFrames(keyframe)) {
      if (neighbours.size() >= static_cast<std::size_t>(params_.triangulation_neighbours)) break;
      neighbours.insert(id);
    }
    if (const auto previous = map.keyFrame(keyframe).previous) neighbours.insert(*previous);
    for (const KeyFrameId n : neighbours) {
      counters_.points_created += triangulateBetweenKeyFrames(map, keyframe, n, rig_, params_.triangulation).created;
    }
    for (auto it = map.mapPoints().lower_bound(before); it != map.mapPoints().end(); ++it) recent_points_.push_back(it->first);
    cullPoints(map, keyframe);
    if (params_.fuse_points) {
      const PointFusionCounts fused = fuseWithNeighbours(map, keyframe, {neighbours.begin(), neighbours.end()}, rig_, params_.fusion);
      counters_.points_fused += fused.merged;
      counters_.fusion_observations += fused.observations_added;
      counters_.fusions_refused += fused.refused_inconsistent;
      unpublished_merges_.insert(unpublished_merges_.end(), fused.merges.begin(), fused.merges.end());
    }
  }

  const std::size_t moves = map_moves_.load();
  const UnlockedSolve unlocked{[&] { return map_moves_.load() == moves; }, nullptr};
  // While the full BA runs, it holds the map's keyframes and their preintegrations: points only.
  if (!global_ba_running_) {
    try {
      if (inertial_initialized_) {
        std::vector<KeyFrameId> window;
        {
          const std::shared_lock lock(map.mutex());
          window = keyFrameChain(map, keyframe, static_cast<std::size_t>(params_.local_ba_window));
        }
        const LocalBundleAdjustmentSummary s = localInertialBundleAdjustment(map, window, rig_, params_.local_ba, &unlocked);
        if (s.discarded) ++counters_.local_ba_discarded;
      } else {
        std::vector<KeyFrameId> window{keyframe};
        {
          const std::shared_lock lock(map.mutex());
          for (const auto& [id, shared] : map.covisibleKeyFrames(keyframe)) {
            if (window.size() >= static_cast<std::size_t>(params_.local_ba_window)) break;
            window.push_back(id);
          }
        }
        const LocalBundleAdjustmentSummary s = localBundleAdjustment(map, window, rig_, params_.local_ba, &unlocked);
        if (s.discarded) ++counters_.local_ba_discarded;
      }
    } catch (const Error& e) {
      spdlog::debug("local BA skipped: {}", e.what());
    }
  }
  startPendingGlobalBundleAdjustment(map, keyframe);

  const std::unique_lock lock(map.mutex());
  if (global_ba_running_) {
    if (loop_detector_ && map.hasKeyFrame(keyframe)) loop_detector_->add(map.keyFrame(keyframe));
    return;
  }
  if (!inertial_initialized_) {
    tryInertialInitialization(map, keyframe);
  } else if (scale_from_seed_ || seed_scale_unconfirmed_) {
    checkSeededScale(map, keyframe);
  } else if (refinements_done_ < params_.inertial_refine_after_s.size() &&
             map.keyFrame(keyframe).t - inertial_init_time_ >= params_.inertial_refine_after_s[refinements_done_]) {
    refineInertial(map, keyframe);
    ++refinements_done_;
  }
  if (params_.cull_keyframes) cullKeyFrames(map, keyframe);
  if (loop_detector_) detectLoop(map, keyframe);
}

// Frames referencing a culled keyframe move to its predecessor, keeping their world pose.
void VisualInertialSlam::cullKeyFrames(Map& map, KeyFrameId keyframe) {
  const KeyFrameCullingState state{inertial_initialized_, refinements_done_ >= params_.inertial_refine_after_s.size()};
  const auto follow = [&](KeyFrameId culled, KeyFrameId previous) {
    const SE3 T_previous_culled = map.keyFrame(previous).T_world_imu.inverse() * map.keyFrame(culled).T_world_imu;
    const std::lock_guard lock(frames_mutex_);
    for (FramePose& f : frames_) {
      if (f.reference != culled) continue;
      f.reference = previous;
      f.T_reference_imu = T_previous_culled * f.T_reference_imu;
    }
  };
  counters_.keyframes_culled += cullRedundantKeyFrames(map, keyframe, state, params_.culling, follow).size();
}

// ORB-SLAM3's MapPointCulling on the points of the last keyframes: found by tracking in too few of the
// frames that should have seen it, or seen by too few keyframes two keyframes after its creation.
void VisualInertialSlam::cullPoints(Map& map, KeyFrameId keyframe) {
  std::vector<MapPointId> still_recent;
  for (const MapPointId id : recent_points_) {
    if (!map.hasMapPoint(id)) continue;
    const MapPoint& point = map.mapPoint(id);
    const KeyFrameId age = keyframe - point.reference.keyframe;
    if (static_cast<double>(point.found) < params_.point_min_found_ratio * static_cast<double>(point.visible) ||
        (age >= 2 && point.observations.size() <= 2)) {
      map.eraseMapPoint(id);
      ++counters_.points_culled;
    } else if (age < 3) {
      still_recent.push_back(id);
    }
  }
  recent_points_ = std::move(still_recent);
}

std::vector<KeyFrameId> VisualInertialSlam::keyFrameChain(const Map& map, KeyFrameId newest, std::size_t max_length) const {
  std::vector<KeyFrameId> chain;
  for (std::optional<KeyFrameId> k = newest; k && map.hasKeyFrame(*k) && chain.size() < max_length;
       k = map.keyFrame(*k).previous) {
    chain.push_back(*k);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// The window ends at the keyframe local mapping has just processed, not at tracking's newest: a keyframe
// still waiting for the mapper has a pose from tracking alone, and on the threaded floor_2-2025-10-28
// clip one such keyframe at the end of the window made the MAP read accelerometer biases of 0.06-1.85
// m/s^2 (true about 0.06; the 7 windows without one gave 0.061-0.075).
void VisualInertialSlam::tryInertialInitialization(Map& map, KeyFrameId mapped) {
  const std::vector<KeyFrameId> chain = keyFrameChain(map, mapped, map.keyFrames().size());
  const int min_keyframes = scale_from_seed_ ? params_.seeded_inertial_init_min_keyframes : params_.inertial_init_min_keyframes;
  if (chain.size() < static_cast<std::size_t>(min_keyframes)) return;
  if (map.keyFrame(chain.back()).t - map.keyFrame(chain.front()).t < params_.inertial_init_after_s) return;
  ++counters_.inertial_init_attempts;
  InertialInitInput input = inertialInput(map, chain);
  if (scale_from_seed_) input.log_scale_prior_sigma = params_.seeding.seed_log_scale_sigma;
  const InertialInitResult result = initializeInertial(input, inertialInitParams());
  if (!result.success) {
    counters_.inertial_failure = result.failure;
    return;
  }
  applyInertialAlignment(map, chain, result);
  inertial_initialized_ = true;
  inertial_init_time_ = map.keyFrame(chain.back()).t;
  if (!metric_scale_t_) metric_scale_t_ = inertial_init_time_.load();
  counters_.inertial_scale = result.scale;
  if (result.scale_observed) {
    if (!observed_scale_t_) observed_scale_t_ = inertial_init_time_.load();
    if (scale_from_seed_) {
      counters_.seed_scale_correction = result.scale;
      dropUnmeasuredSeedPoints(map);
    }
    scale_from_seed_ = false;
  }
  spdlog::debug("IMU initialized at t={:.2f} s: scale {:.3f} (IMU sigma(log s) {:.3f}), |gyro bias| {:.4f} rad/s, |accel bias| {:.3f} m/s^2",
                inertial_init_time_, result.scale, result.imu_log_scale_sigma, result.bias.gyro.norm(), result.bias.accel.norm());
  fullInertialBundleAdjustment(map, *last_keyframe_);
  relocatePremapFrames(map);
  // A seeded map is merged once its scale is the IMU's: the merged map is no longer rescaled.
  if (lost_map_ && !scale_from_seed_) merge_pending_ = true;
}

InertialInitParams VisualInertialSlam::inertialInitParams() const {
  InertialInitParams params = params_.inertial;
  if (scale_from_seed_ && params_.seeded_visual_position_sigma_m > 0.0) {
    params.visual_position_sigma_m = params_.seeded_visual_position_sigma_m;
  }
  return params;
}

// The points the seed put at its median range: they held the rotation at rest; in motion their
// guessed depths pull the poses, so they go once the IMU measures the scale (the walk has given its own
// points by then).
void VisualInertialSlam::dropUnmeasuredSeedPoints(Map& map) {
  std::size_t dropped = 0;
  for (const MapPointId id : seed_unmeasured_) {
    if (!map.hasMapPoint(id)) continue;
    map.eraseMapPoint(id);
    ++dropped;
  }
  seed_unmeasured_.clear();
  counters_.seed_points_dropped += dropped;
  spdlog::debug("{} seeded points without a measured range dropped", dropped);
}

bool VisualInertialSlam::rescaleByImu(Map& map, const std::vector<KeyFrameId>& chain) {
  const InertialInitResult result = initializeInertial(inertialInput(map, chain), inertialInitParams());
  const double t = map.keyFrame(chain.back()).t;
  if (!result.success) {
    spdlog::debug("the IMU keeps the scale at t={:.2f} s: {}", t, result.failure);
    return false;
  }
  // A map held in the plan's or a merged map's frame keeps its scale; the measurement still tells that
  // the IMU has seen enough motion to stop trusting the seed.
  if (rescaleAllowed(map)) {
    applyInertialAlignment(map, chain, result);
    counters_.refined_scales.push_back(result.scale);
    map_scale_ = map_scale_ * result.scale;
    spdlog::debug("IMU rescaling at t={:.2f} s: scale x{:.4f}", t, result.scale);
  }
  if (!observed_scale_t_) observed_scale_t_ = t;
  if (scale_from_seed_) {
    counters_.seed_scale_correction = result.scale;
    if (lost_map_) merge_pending_ = true;
    dropUnmeasuredSeedPoints(map);
    seed_scale_unconfirmed_ = true;
  }
  scale_from_seed_ = false;
  if (seed_scale_unconfirmed_ && result.log_scale_sigma <= params_.seeded_scale_confirm_sigma) {
    seed_scale_unconfirmed_ = false;
    // The refinements (ORB-SLAM3's VIBA 1 and 2) count from here, as from a monocular map's
    // initialization: the window at rest said little about the accelerometer bias.
    inertial_init_time_ = t;
  }
  return true;
}

// The seeded scale holds until the IMU sees enough acceleration to measure it; the first measurement
// replaces it (the seed's depths came from a centimetre baseline), and the next ones until one is
// as sure as a monocular map's window of walking makes its first (seeded_scale_confirm_sigma).
void VisualInertialSlam::checkSeededScale(Map& map, KeyFrameId keyframe) {
  const double t = map.keyFrame(keyframe).t;
  if (t - last_scale_check_t_ < params_.seeded_scale_check_interval_s) return;
  last_scale_check_t_ = t;
  if (rescaleByImu(map, keyFrameChain(map, keyframe, map.keyFrames().size()))) fullInertialBundleAdjustment(map, *last_keyframe_);
}

// The map into the MAP's metric, gravity-aligned frame (inertial_alignment.hpp), with the keyframes
// tracking added after the window (local mapping has not reached them). A frame after its reference
// keyframe whose tracked pose disagrees with the IMU's propagation from that keyframe's new state takes
// the propagation: its pose relative to the keyframe is in the map's unit of when it was tracked, and a
// local BA can have changed that unit since (demo_dark's second map: from 0.068 to 0.69 m; the frames
// sawed by up to 1.7 m). Frames after the window's newest keyframe had tracking alone: they take the
// propagation from it, as the keyframes after it do (two on a failing view were 18 m off).
void VisualInertialSlam::applyInertialAlignment(Map& map, const std::vector<KeyFrameId>& chain,
                                                const InertialInitResult& result) {
  const Eigen::Vector3d lever = rig_.cameras[static_cast<std::size_t>(params_.initializer.camera)].T_imu_cam.translation();
  std::vector<KeyFrameId> newer;
  for (std::optional<KeyFrameId> k = last_keyframe_; k && map.hasKeyFrame(*k) && *k != chain.back(); k = map.keyFrame(*k).previous) {
    newer.push_back(*k);
  }
  std::reverse(newer.begin(), newer.end());
  if (!newer.empty() && map.keyFrame(newer.front()).previous != chain.back()) newer.clear();  // not the window's successors
  const std::lock_guard frames_lock(frames_mutex_);
  std::vector<std::optional<SE3>> frame_poses;
  for (std::size_t i = 0; i < frames_.size(); ++i) frame_poses.push_back(framePoseUnlocked(map, i));
  alignMapToInertial(map, chain, newer, result, lever);
  const KeyFrame& newest = map.keyFrame(chain.back());
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (!frame_poses[i] || !frames_[i].reference) continue;
    const KeyFrame& reference = map.keyFrame(*frames_[i].reference);
    SE3 T_world_imu = alignedPose(*frame_poses[i], result, lever);
    const bool after_window = frames_[i].t > newest.t;
    if (after_window || frames_[i].t > reference.t) {
      const KeyFrame& source = after_window ? newest : reference;
      const auto predicted = imu_.propagate(source.navState(), source.bias, frames_[i].t, preintegration_.gravity);
      if (predicted && (after_window || (predicted->p_world - T_world_imu.translation()).norm() > kMaxFrameImuDisagreement_m)) {
        T_world_imu = SE3(predicted->R_world_imu, predicted->p_world);
      }
    }
    frames_[i].T_reference_imu = reference.T_world_imu.inverse() * T_world_imu;
  }
}

InertialInitInput VisualInertialSlam::inertialInput(const Map& map, const std::vector<KeyFrameId>& chain) const {
  InertialInitInput input;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const KeyFrame& kf = map.keyFrame(chain[k]);
    input.visual_poses.push_back(kf.T_world_imu);
    if (k > 0) input.preintegrations.push_back(kf.preintegration);
  }
  input.bias_prior = map.keyFrame(chain.back()).bias;
  return input;
}

// ORB-SLAM3's refinements of the IMU initialization (VIBA 1 and 2): the inertial-only MAP again, on
// the longer map, which observes scale and gravity better; the map is rescaled and re-levelled by its
// answer, then the full inertial BA runs. After a plan correction the map is held in the plan frame
// (its keyframes carry plan priors), so only the full BA runs then.
void VisualInertialSlam::refineInertial(Map& map, KeyFrameId mapped) {
  const std::vector<KeyFrameId> chain = keyFrameChain(map, mapped, map.keyFrames().size());
  if (params_.refine_scale && chain.size() >= 3) rescaleByImu(map, chain);
  fullInertialBundleAdjustment(map, *last_keyframe_);
}

bool VisualInertialSlam::rescaleAllowed(const Map& map) const {
  const bool on_plan = std::any_of(map.keyFrames().begin(), map.keyFrames().end(),
                                   [](const auto& entry) { return entry.second.plan_prior.has_value(); });
  return !on_plan && !map_frame_held_;
}

LocalBundleAdjustmentSummary VisualInertialSlam::fullInertialBundleAdjustment(Map& map, KeyFrameId newest,
                                                                              const UnlockedSolve* unlocked) {
  LocalBundleAdjustmentParams params = params_.local_ba;
  params.max_iterations = params_.full_ba_iterations;
  std::vector<KeyFrameId> chain;
  {
    std::shared_lock lock(map.mutex(), std::defer_lock);
    if (unlocked) lock.lock();  // else the caller holds the unique lock
    chain = keyFrameChain(map, newest, map.keyFrames().size());
  }
  const LocalBundleAdjustmentSummary s = localInertialBundleAdjustment(map, chain, rig_, params, unlocked);
  spdlog::debug("full inertial BA: {} keyframes, {} points, {} observations ({} removed), cost {:.1f} -> {:.1f}{}",
                s.keyframes_optimized, s.points, s.observations, s.observations_removed, s.initial_cost, s.final_cost,
                s.discarded ? " (discarded: the map moved)" : "");
  return s;
}

// The full BA after a loop or a merge takes seconds on a long map; it is solved holding no lock as the
// local BA is, and tried again at the next keyframe when the map moved meanwhile. Threaded, it runs on
// its own thread, as ORB-SLAM3's loop closing runs it beside local mapping: run by local mapping, it
// held local mapping for its seconds, tracking got no new points and was lost (floor_1 seed 3: 2.7 s
// after the loop at 101 s, then a new map put back by dead reckoning). Meanwhile local mapping only
// makes points (its BA, keyframe culling and IMU refinements would change what the full BA holds), and
// what it adds follows the solution (solve_followers.hpp).
void VisualInertialSlam::startPendingGlobalBundleAdjustment(Map& map, KeyFrameId keyframe) {
  if (global_ba_running_ || !global_ba_pending_.exchange(false)) return;
  if (!mapper_.joinable()) {
    globalBundleAdjustment(map, keyframe);
    return;
  }
  joinGlobalBundleAdjustment();  // the last one has finished
  global_ba_running_ = true;
  global_ba_ = std::thread([this, &map, keyframe] {
    try {
      globalBundleAdjustment(map, keyframe);
    } catch (...) {
      const std::lock_guard failure(queue_mutex_);
      mapping_failure_ = std::current_exception();
    }
    global_ba_running_ = false;
  });
}

void VisualInertialSlam::globalBundleAdjustment(Map& map, KeyFrameId keyframe) {
  const std::size_t before = map_moves_.load();
  const UnlockedSolve unlocked{[&] { return map_moves_.load() == before; },
                               [&](const std::map<KeyFrameId, SE3>& moved, const std::set<MapPointId>& points) {
                                 const FollowedSolve followed = followSolve(map, moved, points);
                                 counters_.global_ba_followers += followed.keyframes;
                                 if (followed.keyframes > 0) {
                                   spdlog::debug("full inertial BA: {} keyframes and {} points made meanwhile follow it",
                                                 followed.keyframes, followed.points);
                                 }
                               }};
  ++counters_.global_bas;
  if (!fullInertialBundleAdjustment(map, keyframe, &unlocked).discarded) return;
  ++counters_.global_bas_discarded;
  global_ba_pending_ = true;
}

void VisualInertialSlam::joinGlobalBundleAdjustment() {
  if (global_ba_.joinable()) global_ba_.join();
}

void VisualInertialSlam::resetMap() {
  waitForMapping();
  spdlog::debug("tracking lost for more than {} s: starting a new map", params_.max_lost_s);
  // A map given up once inertial waits for the next one; a later map given up before its IMU was
  // initialized leaves the wait to the map after it.
  if (params_.merge_maps && inertial_initialized_ && last_keyframe_) {
    const Map& map = atlas_.activeMap();
    const std::shared_lock lock(map.mutex());
    const KeyFrame& last = map.keyFrame(*last_keyframe_);
    lost_map_ = LostMap{map.id(), last.id, last.navState(), last.bias};
  }
  if (loop_detector_ && params_.loop_closing.merge_maps && inertial_initialized_ && last_keyframe_) {
    const std::lock_guard lock(loop_mutex_);
    earlier_maps_.push_back(atlas_.activeMap().id());
  }
  atlas_.createMap();
  map_ready_ = false;
  last_keyframe_.reset();
  last_tracked_.reset();
  before_last_tracked_.reset();
  init_reference_.reset();
  premap_.clear();
  {
    const std::lock_guard lock(premap_mutex_);
    untracked_premap_.clear();
  }
  recent_points_.clear();
  unpublished_merges_.clear();
  inertial_initialized_ = false;
  refinements_done_ = 0;
  map_frame_held_ = false;
  map_scale_ = 1.0;
  scale_from_seed_ = false;
  seed_scale_unconfirmed_ = false;
  seed_unmeasured_.clear();
  seed_pool_.clear();
  last_scale_check_t_ = -1e18;
  ++counters_.map_resets;
}

// Without this they would keep the new map's first keyframe's position (premap frames not tracked).
void VisualInertialSlam::deadReckonLostFrames(const LostMap& lost, double until_t) {
  const SE3 T_imu_last = lost.last.pose().inverse();
  const std::lock_guard lock(frames_mutex_);
  for (FramePose& f : frames_) {
    if (f.tracked || f.t <= lost.last.t || f.t >= until_t) continue;
    const std::optional<NavState> state = imu_.propagate(lost.last, lost.bias, f.t, preintegration_.gravity);
    if (!state) continue;
    f.reference = lost.keyframe;
    f.T_reference_imu = T_imu_last * state->pose();
  }
}

void VisualInertialSlam::mergeIntoLostMap() {
  drainMappingQueue();
  merge_pending_ = false;
  const LostMap lost = *std::exchange(lost_map_, std::nullopt);
  Map& map = atlas_.activeMap();
  if (map.keyFrames().empty()) return;
  Map& old = atlas_.map(lost.map);
  const MapId new_id = map.id();
  Pose4Dof transform;
  {
    const std::scoped_lock lock(map.mutex(), old.mutex());
    const KeyFrame& first = map.keyFrames().begin()->second;
    const double gap = first.t - lost.last.t;
    const std::optional<NavState> predicted = gap <= params_.merge_max_gap_s
                                                  ? imu_.propagate(lost.last, lost.bias, first.t, preintegration_.gravity)
                                                  : std::nullopt;
    if (!predicted) {
      ++counters_.merges_refused;
      spdlog::debug("map {} not merged into map {}: {:.1f} s of dead reckoning", new_id, lost.map, gap);
      return;
    }
    transform = mergeTransform(*predicted, first.T_world_imu);
    moveMapRigidly(map, transform);
    old.absorb(map);
    counters_.merge_gaps_s.push_back(gap);
    deadReckonLostFrames(lost, first.t);
  }
  atlas_.setActiveMap(old.id());
  atlas_.eraseMap(new_id);
  {
    const std::lock_guard lock(loop_mutex_);
    std::erase(earlier_maps_, old.id());  // active again: no longer one to be revisited
  }
  // The motion model's frames are world poses outside the map: they move with it.
  for (auto* tracked : {&last_tracked_, &before_last_tracked_}) {
    if (*tracked) (*tracked)->second = applyCorrection(transform, (*tracked)->second);
  }
  ++map_moves_;
  map_frame_held_ = true;
  ++counters_.maps_merged;
  spdlog::debug("map {} merged into map {} after {:.2f} s of dead reckoning: yaw {:.1f} deg, shift ({:.2f} {:.2f} {:.2f}) m",
                new_id, old.id(), counters_.merge_gaps_s.back(), transform.yaw * 180.0 / M_PI, transform.t.x(),
                transform.t.y(), transform.t.z());
}

std::optional<SE3> VisualInertialSlam::framePose(std::size_t index) const {
  const Map& map = atlas_.activeMap();
  const std::shared_lock lock(map.mutex());
  const std::lock_guard frames_lock(frames_mutex_);
  return framePoseUnlocked(map, index);
}

double VisualInertialSlam::frameTime(std::size_t index) const {
  const std::lock_guard lock(frames_mutex_);
  return frames_.at(index).t;
}

std::optional<SE3> VisualInertialSlam::framePoseUnlocked(const Map& map, std::size_t index) const {
  const FramePose& f = frames_.at(index);
  if (!f.reference || !map.hasKeyFrame(*f.reference)) return std::nullopt;
  return map.keyFrame(*f.reference).T_world_imu * f.T_reference_imu;
}

std::optional<SE3> VisualInertialSlam::propagatedPose(double t) const {
  if (!inertial_initialized_) return std::nullopt;
  const Map& map = atlas_.activeMap();
  const std::shared_lock lock(map.mutex());
  const KeyFrame* nearest = nullptr;
  for (const auto& [id, kf] : map.keyFrames()) {
    if (!nearest || std::abs(kf.t - t) < std::abs(nearest->t - t)) nearest = &kf;
  }
  if (!nearest || std::abs(nearest->t - t) > params_.max_dead_reckoning_s) return std::nullopt;
  const std::optional<NavState> propagated = imu_.propagate(nearest->navState(), nearest->bias, t, preintegration_.gravity);
  if (!propagated) return std::nullopt;
  return propagated->pose();
}

nlohmann::json VisualInertialSlam::statistics() const {
  const Map& map = atlas_.activeMap();
  return {{"frames", counters_.frames},
          {"frames_tracked", counters_.tracked},
          {"frames_lost", counters_.lost},
          {"frames_imu_propagated", counters_.imu_propagated},
          {"keyframes_while_lost", counters_.keyframes_while_lost},
          {"relocalization_attempts", counters_.relocalization_attempts},
          {"relocalized", counters_.relocalized},
          {"frames_tracked_before_the_map", counters_.premap_tracked},
          {"frames_before_the_map_dead_reckoned_at_imu_init", counters_.premap_relocated},
          {"frames_before_the_map_tracked_at_imu_init", counters_.premap_retracked},
          {"map_resets", counters_.map_resets},
          {"maps_merged", counters_.maps_merged},
          {"merges_refused", counters_.merges_refused},
          {"merge_dead_reckoning_s", counters_.merge_gaps_s},
          {"loop_closing", loopStatistics()},
          {"initializer", counters_.initializer},
          {"time_to_metric_scale_s", metric_scale_t_ && first_frame_t_ ? nlohmann::json(*metric_scale_t_ - *first_frame_t_)
                                                                        : nlohmann::json(nullptr)},
          {"time_to_imu_observed_scale_s", observed_scale_t_ && first_frame_t_
                                               ? nlohmann::json(*observed_scale_t_ - *first_frame_t_)
                                               : nlohmann::json(nullptr)},
          {"seeding_attempts", counters_.seeding_attempts},
          {"seeding_skipped_moving", counters_.seeding_skipped_moving},
          {"seeded_maps", counters_.seeded_maps},
          {"seed_matches", counters_.seed_matches},
          {"seed_corner_matches", counters_.seed_corner_matches},
          {"seed_pooled_matches", counters_.seed_pooled_matches},
          {"seed_band_features", counters_.seed_band_features},
          {"seed_median_range_m", counters_.seed_median_range_m},
          {"seed_scale_correction", counters_.seed_scale_correction},
          {"seed_points_dropped", counters_.seed_points_dropped},
          {"keyframes_created", counters_.keyframes},
          {"keyframes_in_map", map.keyFrames().size()},
          {"keyframes_culled", counters_.keyframes_culled},
          {"points_in_map", map.mapPoints().size()},
          {"points_created", counters_.points_created},
          {"points_culled", counters_.points_culled},
          {"points_fused", counters_.points_fused},
          {"observations_added_by_fusion", counters_.fusion_observations},
          {"fusions_refused_inconsistent", counters_.fusions_refused},
          {"plan_corrections", counters_.plan_corrections},
          {"plan_corrections_ignored", counters_.plan_corrections_ignored},
          {"plan_keyframes_moved", counters_.plan_keyframes_moved},
          {"inertial_initialized", inertial_initialized_.load()},
          {"inertial_init_attempts", counters_.inertial_init_attempts},
          {"inertial_scale", counters_.inertial_scale},
          {"inertial_refined_scales", counters_.refined_scales},
          {"inertial_last_failure", counters_.inertial_failure},
          {"time_extraction_s", counters_.extraction_s},
          {"time_tracking_s", counters_.tracking_s},
          {"local_mapping_thread", mapper_.joinable()},
          {"local_ba_discarded", counters_.local_ba_discarded},
          {"global_bas", counters_.global_bas},
          {"global_bas_discarded", counters_.global_bas_discarded},
          {"global_ba_followers", counters_.global_ba_followers},
          {"time_local_mapping_s", counters_.mapping_s}};
}

}  // namespace mvp
