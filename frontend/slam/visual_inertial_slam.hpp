#pragma once
// The multi-camera visual-inertial SLAM of the paper's Sec. III-B, as one object the pipeline module
// feeds frame by frame: every rig camera is tracked monocularly against one shared map, and the IMU
// constrains one trajectory.
//
// Per frame: ORB features of every used camera; before a map exists, the monocular two-view initializer
// on `initializer.camera` against a reference frame (replaced when it grows older than
// `init_window_s`); then tracking against the local map (points of the keyframes covisible with the
// last keyframe) from a predicted pose: gyro rotation and constant velocity until the IMU is
// initialized, IMU preintegration from the last keyframe after. A keyframe is made when the tracked
// points fall below `keyframe_tracked_ratio` of the last keyframe's or `keyframe_max_interval_s` has
// passed (`keyframe_interval_before_imu_s` until the IMU is initialized); local mapping then
// triangulates new points per camera with its covisible neighbours, culls points that tracking rarely
// finds, fuses duplicated points with the neighbours (across cameras too),
// runs local BA (visual before the IMU is initialized, inertial after) and culls redundant keyframes.
// The IMU is initialized once the map spans `inertial_init_after_s` (scale, gravity, biases, then a
// full inertial BA), and refined at the `inertial_refine_after_s` marks (the inertial-only MAP again on
// the longer map, then a full inertial BA).
//
// Every frame gets a pose: tracked frames relative to their reference keyframe (so later optimization
// of the keyframes carries over, as ORB-SLAM3 records its trajectory), frames before the map tracked
// against the first map once it exists, frames that cannot be tracked propagated by the IMU from the
// last keyframe once it is initialized.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/config/config.hpp"
#include "core/pipeline/messages.hpp"
#include "core/rig.hpp"
#include "frontend/features/orb_extractor.hpp"
#include "frontend/inertial/inertial_initializer.hpp"
#include "frontend/initialization/cross_camera_seeding.hpp"
#include "frontend/initialization/monocular_map_initializer.hpp"
#include "frontend/loop/loop_correction.hpp"
#include "frontend/loop/loop_detector.hpp"
#include "frontend/map/atlas.hpp"
#include "frontend/mapping/keyframe_culling.hpp"
#include "frontend/mapping/local_bundle_adjustment.hpp"
#include "frontend/mapping/point_fusion.hpp"
#include "frontend/mapping/temporal_triangulation.hpp"
#include "frontend/slam/imu_buffer.hpp"
#include "frontend/tracking/local_map_tracking.hpp"
#include "frontend/tracking/relocalization.hpp"

namespace mvp {

struct VisualInertialSlamParams {
  OrbExtractorParams extractor;
  MonocularMapInitializerParams initializer;
  CrossCameraSeedingParams seeding;  // YAML: initializer.seeding; used when the strategies start with it
  LocalMapTrackingParams tracking;
  TemporalTriangulationParams triangulation;
  PointFusionParams fusion;
  bool fuse_points = true;  // off: the no-fusion ablation
  KeyFrameCullingParams culling;
  bool cull_keyframes = true;  // off: the no-culling ablation
  LocalBundleAdjustmentParams local_ba;
  InertialInitParams inertial;
  RelocalizationParams relocalization;
  // A frame that cannot be tracked from the prediction is relocalized against the points of the keyframes
  // within relocalization_radius_m of the predicted position (the IMU's guess keeps the search local;
  // ours, standing in for the keyframe database of place recognition), at most once per interval (the
  // descriptor search costs ~0.1 s).
  bool relocalize = true;
  double relocalization_interval_s = 0.25;
  double relocalization_radius_m = 10.0;
  // A keyframe's map view lists the local map's points (0) or, when positive, the points of every
  // keyframe within this distance of it: followers that fit structure (the wall module) then see what
  // earlier passes mapped, not only the tracking window.
  double map_view_radius_m = 0.0;
  std::vector<int> cameras;               // rig cameras used; empty = all
  bool parallel_extraction = true;        // one thread per camera (off in the deterministic mode)
  bool mapping_thread = false;            // local mapping in its own thread (the module's threaded mode)
  double init_window_s = 1.0;             // oldest reference frame of the two-view initialization
  double keyframe_max_interval_s = 0.5;   // ORB-SLAM3 (inertial): at least two keyframes per second
  // Ours: stands in for ORB-SLAM3's "local mapping is idle" condition, which the sequential mode
  // would always meet (a keyframe per frame).
  double keyframe_min_interval_s = 0.1;
  double keyframe_tracked_ratio = 0.9;    // ORB-SLAM3 thRefRatio (monocular)
  // Before the IMU initialization a keyframe at least this often: ORB-SLAM3 (inertial) makes one every
  // 0.25 s then, so the initialization has its 10 keyframes soon after its 2 s. ORB-SLAM3 makes them on
  // time alone; ours keeps the tracked-ratio rule too, as a thin two-view map is lost within 0.25 s
  // without it. 0: keyframe_max_interval_s from the start.
  double keyframe_interval_before_imu_s = 0.25;
  int local_keyframes = 20;               // covisible keyframes whose points tracking searches
  int triangulation_neighbours = 10;      // ORB-SLAM3 monocular: 30 with a larger map; ours is smaller
  int local_ba_window = 10;               // ORB-SLAM3: 10 keyframes in the inertial local BA
  double inertial_init_after_s = 2.0;     // ORB-SLAM3 monocular-inertial
  int inertial_init_min_keyframes = 10;   // ORB-SLAM3
  // A seeded map (its scale known roughly) is initialized with fewer keyframes: gravity and the biases
  // need a few preintegrations only, and at rest keyframes come every keyframe_max_interval_s (ours: 5
  // puts the initialization at 2 s, within the 3 s the issue asks).
  int seeded_inertial_init_min_keyframes = 5;
  // Until the IMU itself observes the scale of a seeded map, the inertial-only MAP is tried again without
  // the seed's prior at most this often; its first success rescales the map (then the full inertial BA).
  double seeded_scale_check_interval_s = 1.0;
  // The checks go on, rescaling each time, until the IMU's scale sigma (log) is at most this: the first
  // measurement comes about 0.5 s into the walk, at the 0.1 a monocular map accepts after 2 s of it
  // (ours: 0.03, what that monocular window gave on the demo tours).
  double seeded_scale_confirm_sigma = 0.03;
  // The keyframe poses' position sigma in the inertial-only MAP of a seeded map until the IMU first
  // measures its scale, in place of inertial.visual_position_sigma_m (0: that one). Their path, tracked
  // against points the seed put at one guessed range, is bent, not only scaled; held at 2 mm the MAP
  // can read the bend as an accelerometer bias (up to 0.46 m/s^2 on floor_2-2025-10-28). 1 cm
  // (configs/ablations/seeded_loose_poses.yaml) fixed that but brought failures of its own, so it is
  // not the default (docs/frontend.md).
  double seeded_visual_position_sigma_m = 0.0;
  std::vector<double> inertial_refine_after_s{5.0, 15.0};  // ORB-SLAM3's VIBA 1 and 2
  bool refine_scale = true;  // inertial-only scale and gravity before those BAs (off: the full BA alone)
  int full_ba_iterations = 20;
  double point_min_found_ratio = 0.25;    // ORB-SLAM3 MapPointCulling
  int max_premap_frames = 300;            // frames kept to be tracked once the first map exists
  // Lost longer than this (no frame tracked), the map is given up and a new one started: before the IMU
  // is initialized there is nothing to propagate with, after it the IMU prediction has drifted too far
  // to find the map again.
  double max_lost_s = 3.0;
  // Once inertial, the IMU's prediction enters the frame's pose optimization as a prior with the
  // preintegration's sigmas plus these (ours: what the prior does not hold, the keyframe's own pose and
  // velocity uncertainty).
  bool inertial_tracking_prior = true;
  double prior_rotation_floor_rad = 0.0035;  // 0.2 degrees
  double prior_translation_floor_m = 0.02;
  double prior_velocity_sigma = 0.1;         // m/s
  int min_inliers_inertial = 15;          // ORB-SLAM3: a frame with the IMU initialized is tracked with 15
  double lost_keyframe_interval_s = 0.3;  // keyframes at the IMU's pose while lost
  // Frames without a pose are dead-reckoned from the nearest keyframe at most this far (error ~ t^3).
  double max_dead_reckoning_s = 5.0;
  // Before the IMU is initialized a lost map has nothing to carry it on: given up after this.
  double max_lost_before_imu_s = 0.3;
  // Inertial map merging (paper Sec. III-B): a map given up once inertial is kept, and the next map is
  // merged into it as soon as that one is inertial, by the 4-DoF transform from the IMU's dead reckoning
  // of the old map's last keyframe to the new map's first. Off: the new map stays on its own (ORB-SLAM3's
  // behaviour without place recognition; the frames of the old map lose their poses).
  bool merge_maps = true;
  // Dead reckoning longer than this is not trusted to place the new map (position error ~ t^3 from the
  // gyro bias): the new map then stays on its own.
  double merge_max_gap_s = 10.0;
  // Loop closing (frontend/loop/): place recognition on the keyframes' ORB words, geometric verification,
  // the 4-DoF essential graph and the fusion of the points mapped twice. Detected on local mapping's
  // thread once the map is inertial, applied on tracking's at its next frame (as plan corrections are).
  struct LoopClosing {
    bool enabled = false;
    std::string vocabulary = "configs/vocabulary/orb_k10_l4.bin";  // configs/vocabulary/README.md
    LoopDetectionParams detection;
    LoopCorrectionParams correction;
    int fusion_keyframes = 5;  // the current keyframe's covisible ones whose points are fused too
    // The two sides' points merged only where they agree (PointFusionParams::consistent_merges): on
    // floor_1 seed 3 the loop's 61 merges lay 0.9 m apart (median), and the odometry came out 4-5 %
    // long for 10 s after it.
    bool consistent_fusion = true;
    // A full inertial BA after each correction (ORB-SLAM3 runs one): the essential graph alone spreads the
    // drift evenly along the path, the BA puts it where the visual and inertial terms say it came from.
    bool global_ba = true;
    // Map merging through place recognition: the maps given up while inertial and not merged by the IMU
    // (slam.merge_maps off, or a loss longer than merge_max_gap_s) are searched too, and a verified
    // revisit moves the active map into the earlier one's frame by the 4-DoF difference, once.
    bool merge_maps = true;

    // Keys: enabled, vocabulary, detection {..}, correction {..}, fusion_keyframes, consistent_fusion,
    // global_ba, merge_maps.
    static LoopClosing fromConfig(const ConfigNode& node);
  } loop_closing;

  static VisualInertialSlamParams fromConfig(const ConfigNode& node);
};

// The pose of one frame: relative to a keyframe when it has one, so it follows that keyframe's later
// optimization.
struct FramePose {
  double t = 0.0;  // IMU clock
  std::optional<KeyFrameId> reference;
  SE3 T_reference_imu;
  bool tracked = false;
};

class VisualInertialSlam {
 public:
  VisualInertialSlam(const Rig& rig, const VisualInertialSlamParams& params);
  ~VisualInertialSlam();
  VisualInertialSlam(const VisualInertialSlam&) = delete;
  VisualInertialSlam& operator=(const VisualInertialSlam&) = delete;

  void addImu(const ImuSample& sample) { imu_.push(sample); }
  double imuLatest() const { return imu_.latest(); }
  // One rig frame at IMU-clock time t; images[c] for rig camera c (empty = camera missing this frame).
  // Call when the IMU covers t.
  void processFrame(double t, const std::vector<cv::Mat>& images);
  // Returns once the mapping thread has mapped every keyframe given to it (at once without one) and a
  // map merge that waits is done; rethrows what failed in it. Call before reading the final poses or the map.
  void waitForMapping();

  // Body pose of frame `index` (in processFrame order) in the SLAM world frame (gravity-aligned once
  // the IMU is initialized), if it has one.
  std::optional<SE3> framePose(std::size_t index) const;
  // The body pose at IMU time t dead-reckoned from the keyframe nearest in time (forwards or backwards),
  // for frames that have no pose of their own (before the map, lost, in a map given up); needs the IMU
  // initialized.
  std::optional<SE3> propagatedPose(double t) const;
  double frameTime(std::size_t index) const;
  bool inertialInitialized() const { return inertial_initialized_; }
  const Map& map() const { return atlas_.activeMap(); }
  // What the last processFrame's frame did to the map, once: its matched points when it was tracked and
  // the local map when it became a keyframe. Nothing for frames not tracked.
  // The message's stamps_ns are left to the caller.
  std::shared_ptr<MapViewMessage> takeMapView() { return std::exchange(map_view_, nullptr); }
  // The plan integration's write-back (plan_correction.hpp); ignored when it is for another map.
  void applyPlanCorrection(const PlanCorrectionMessage& correction);
  std::size_t planCorrectionsApplied() const { return counters_.plan_corrections; }
  nlohmann::json statistics() const;

 private:
  struct PendingFrame {
    std::size_t index;
    RigFrame frame;
  };
  // The map given up while inertial, and its last keyframe's state, waiting for the next map to merge.
  struct LostMap {
    MapId map;
    KeyFrameId keyframe;  // its last keyframe, whose state `last` is
    NavState last;
    ImuBias bias;
  };

  RigFrame extract(double t, const std::vector<cv::Mat>& images) const;
  void initializeMap(std::size_t index, RigFrame frame, const std::vector<cv::Mat>& images);
  void trackPremapFrames(Map& map);
  void relocatePremapFrames(Map& map);
  struct Prediction {
    SE3 pose;
    std::optional<PosePrior> prior;  // once the IMU is initialized
  };
  Prediction predictPose(double t) const;
  struct TrackOutcome {
    std::optional<KeyFrameId> keyframe;  // made of this frame, to be mapped
    bool tracked = false;                // false: a keyframe at the IMU's pose while lost
    bool map_lost = false;               // lost too long: the map is to be given up
  };
  void trackAndMap(std::size_t index, const RigFrame& frame);
  // The caller holds the map's unique lock.
  TrackOutcome track(std::size_t index, const RigFrame& frame);
  void setFrame(std::size_t index, const FramePose& pose);
  std::optional<SE3> framePoseUnlocked(const Map& map, std::size_t index) const;
  void mappingLoop();
  void rethrowMappingFailure();
  void drainMappingQueue();
  std::vector<MapPointId> localPoints(const Map& map) const;
  // The points of the keyframes within `radius_m` of `position`.
  std::vector<MapPointId> pointsNear(const Map& map, const Eigen::Vector3d& position, double radius_m) const;
  bool needKeyFrame(double t, std::size_t inliers) const;
  KeyFrameId insertKeyFrame(Map& map, const RigFrame& frame, const LocalMapTrackingResult& tracked);
  void localMapping(Map& map, KeyFrameId keyframe);
  bool viewsInertial() const;
  bool scaleSettled() const;
  void recordMapView(const Map& map, const RigFrame& frame, const LocalMapTrackingResult& tracked);
  void recordKeyFrameView(const Map& map, KeyFrameId keyframe);
  void cullPoints(Map& map, KeyFrameId keyframe);
  // `newest` and its IMU predecessors, at most max_length, oldest first.
  std::vector<KeyFrameId> keyFrameChain(const Map& map, KeyFrameId newest, std::size_t max_length) const;
  void tryInertialInitialization(Map& map, KeyFrameId mapped);
  InertialInitInput inertialInput(const Map& map, const std::vector<KeyFrameId>& chain) const;
  void applyInertialAlignment(Map& map, const std::vector<KeyFrameId>& chain, const InertialInitResult& result);
  void refineInertial(Map& map, KeyFrameId mapped);
  // The map's scale from the IMU alone, the seed's prior dropped; true when it was observed and applied.
  bool rescaleByImu(Map& map, const std::vector<KeyFrameId>& chain);
  // A seeded map whose scale the IMU has not observed yet: try again (rate-limited).
  void checkSeededScale(Map& map, KeyFrameId keyframe);
  void dropUnmeasuredSeedPoints(Map& map);
  // The inertial-only MAP's parameters for the active map: looser poses while its scale is the seed's.
  InertialInitParams inertialInitParams() const;
  // False once the map is held in a frame it must keep: on the plan, or merged into a lost map.
  bool rescaleAllowed(const Map& map) const;
  // Tries the cross-camera seeding on one frame; true when it built the map.
  bool seedMap(std::size_t index, const RigFrame& frame, const std::vector<cv::Mat>& images);
  // First frame's pose before any map: level by the accelerometer, yaw and position zero.
  SE3 levelledPose(double t) const;
  void startMapAt(std::size_t first_index, double first_t, KeyFrameId first, std::size_t last_index,
                  double last_t, KeyFrameId last, std::size_t points);
  void cullKeyFrames(Map& map, KeyFrameId keyframe);
  // Every keyframe of `newest`'s IMU chain; without `unlocked` the caller holds the map's unique lock.
  LocalBundleAdjustmentSummary fullInertialBundleAdjustment(Map& map, KeyFrameId newest,
                                                            const UnlockedSolve* unlocked = nullptr);
  // The full BA a loop or a merge asked for, from local mapping at `keyframe`: threaded, on its own
  // thread; single-threaded, in place.
  void startPendingGlobalBundleAdjustment(Map& map, KeyFrameId keyframe);
  void globalBundleAdjustment(Map& map, KeyFrameId keyframe);
  void joinGlobalBundleAdjustment();
  void resetMap();
  // Once the new map is inertial, moves it into the map given up before it (tracking's thread, with
  // local mapping idle).
  void mergeIntoLostMap();
  // The frames of the lost interval that no map tracked, dead-reckoned from the lost map's last keyframe.
  void deadReckonLostFrames(const LostMap& lost, double until_t);
  // Local mapping's loop step (the caller holds the map's unique lock): the keyframe's words into the
  // database and, once inertial, a loop searched and its correction solved, left for tracking's thread.
  void detectLoop(Map& map, KeyFrameId keyframe);
  // Tracking's thread: the correction solved by local mapping written back and the two sides fused.
  void applyPendingLoop();
  struct PendingLoop;
  // The points mapped on both sides of a loop (or a merge) fused; the caller holds the map's unique lock.
  void fuseLoopSides(Map& map, const LoopEdge& edge);
  // Tracking's thread: the active map moved into the earlier map it revisits (with local mapping idle).
  void mergeByPlace(const PendingLoop& merge);
  nlohmann::json loopStatistics() const;

  const Rig& rig_;
  VisualInertialSlamParams params_;
  OrbExtractor extractor_;
  PreintegrationParams preintegration_;
  ImuBuffer imu_;
  Atlas atlas_;

  std::vector<FramePose> frames_;  // guarded by frames_mutex_ (local mapping re-references them)
  mutable std::mutex frames_mutex_;
  std::optional<PendingFrame> init_reference_;
  std::vector<PendingFrame> premap_;
  // The frames before the map it could not track, re-placed once the IMU is initialized.
  std::vector<PendingFrame> untracked_premap_;  // guarded by premap_mutex_
  mutable std::mutex premap_mutex_;
  bool map_ready_ = false;
  std::optional<KeyFrameId> last_keyframe_;
  std::vector<MapPointId> recent_points_;  // created in the last keyframes, on trial (culling)
  // Fusions not yet in a map view; guarded by the map's lock (fusion and views both hold it).
  std::vector<std::pair<MapPointId, MapPointId>> unpublished_merges_;
  std::size_t last_keyframe_tracked_ = 0;
  // The last two tracked frames, for the motion model before the IMU is initialized.
  std::optional<std::pair<double, SE3>> last_tracked_, before_last_tracked_;
  std::atomic<bool> inertial_initialized_ = false;
  std::atomic<double> inertial_init_time_ = 0.0;
  // Plan corrections applied: a local BA solving while one is applied drops its solution.
  std::atomic<std::size_t> map_moves_ = 0;
  std::atomic<std::size_t> refinements_done_ = 0;
  std::shared_ptr<MapViewMessage> map_view_;
  double last_relocalization_attempt_ = -1e18;
  std::optional<LostMap> lost_map_;
  // Set by local mapping when the new map becomes inertial while a lost map waits: its views are not
  // published as inertial until the merge (followers would start over on a map about to disappear).
  std::atomic<bool> merge_pending_ = false;
  // A merged map is held in the first map's frame: the refinements no longer rescale or re-level it.
  std::atomic<bool> map_frame_held_ = false;
  // The active map's lengths against the frame the IMU initialized it in (MapViewMessage::map_scale).
  std::atomic<double> map_scale_ = 1.0;
  std::optional<double> first_frame_t_, metric_scale_t_, observed_scale_t_;
  // The active map was seeded across the cameras and the IMU has not observed its scale yet.
  std::atomic<bool> scale_from_seed_ = false;
  // Measured once by the IMU, not yet to seeded_scale_confirm_sigma.
  std::atomic<bool> seed_scale_unconfirmed_ = false;
  double last_scale_check_t_ = -1e18;
  // The seed's points at the median range, until dropped: left out of the map views, their depths are
  // guesses the wall and plan modules must not fit (guarded by the map's lock).
  std::unordered_set<MapPointId> seed_unmeasured_;
  // Where the seeding cameras' views overlap (sharedBandMasks), from the first search of band corners on.
  std::vector<cv::Mat> seed_band_masks_;
  std::vector<BandRange> seed_pool_;  // ranges of the failed attempts of the last pool_window_s

  // Loop closing: the detector (and its database) is local mapping's; the pending correction passes to
  // tracking's thread under loop_mutex_, which guards the loop edges and the earlier maps too.
  struct PendingLoop {
    MapId map;
    LoopEdge edge;
    LoopSolution solution;
    // A revisit of an earlier map: the map the active one merges into, and where the current keyframe is
    // in that map's frame (no solution then).
    std::optional<MapId> merge_into;
    SE3 T_earlier_current;
  };
  std::unique_ptr<LoopDetector> loop_detector_;
  mutable std::mutex loop_mutex_;
  std::optional<PendingLoop> pending_loop_;
  std::atomic<bool> loop_pending_ = false;
  std::vector<LoopEdge> loop_edges_;
  std::atomic<bool> global_ba_pending_ = false;
  std::atomic<bool> global_ba_running_ = false;  // threaded: its thread has not finished
  std::thread global_ba_;
  // The maps given up while inertial and merged into none, searched for revisits (merge_maps).
  std::vector<MapId> earlier_maps_;

  // Local mapping's thread and its queue of keyframes (threaded mode).
  std::thread mapper_;
  mutable std::mutex queue_mutex_;
  std::condition_variable queue_changed_;
  std::deque<std::pair<Map*, KeyFrameId>> queue_;
  bool stop_mapping_ = false;
  std::exception_ptr mapping_failure_;

  struct Counters {
    std::size_t frames = 0, tracked = 0, lost = 0, imu_propagated = 0, premap_tracked = 0, premap_relocated = 0, premap_retracked = 0, map_resets = 0;
    std::size_t keyframes_while_lost = 0, relocalization_attempts = 0, relocalized = 0;
    std::size_t keyframes = 0, points_created = 0, points_culled = 0, inertial_init_attempts = 0;
    std::size_t points_fused = 0, fusion_observations = 0, fusions_refused = 0, local_ba_discarded = 0,
                global_bas = 0, global_bas_discarded = 0, global_ba_followers = 0,
                keyframes_culled = 0;
    std::size_t plan_corrections = 0, plan_corrections_ignored = 0, plan_keyframes_moved = 0;
    std::size_t maps_merged = 0, merges_refused = 0, maps_merged_by_place = 0;
    std::size_t loops_closed = 0, loops_dropped = 0;
    std::vector<double> loop_shifts_m, loop_yaws_deg;  // each correction at its current keyframe
    double loop_s = 0.0;
    std::vector<double> merge_gaps_s;  // dead-reckoned span of each merge
    double inertial_scale = 0.0;
    std::vector<double> refined_scales;  // each refinement's scale factor
    double extraction_s = 0.0, tracking_s = 0.0, mapping_s = 0.0;
    std::string inertial_failure;
    std::string initializer;  // the strategy that built the first map
    std::size_t seeding_attempts = 0, seeding_skipped_moving = 0, seeded_maps = 0;
    std::size_t seed_matches = 0, seed_corner_matches = 0, seed_band_features = 0;
    std::size_t seed_points_dropped = 0;
    std::size_t seed_pooled_matches = 0;  // of the seed that built the map: ranges of earlier frames
    double seed_median_range_m = 0.0, seed_scale_correction = 0.0;
  } counters_;
};

}  // namespace mvp
