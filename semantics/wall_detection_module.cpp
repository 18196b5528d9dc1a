// Pipeline module `wall_detection` (paper Sec. III-C): follows the SLAM's map through its `map_view`
// messages. Every labelled frame, the map points the frame matched get the segmenter's label at their
// pixel; every keyframe, the wall points of the local map are fitted and the walls tracked. Nothing is
// done before the SLAM's world is gravity-aligned (its IMU initialized): vertical walls need gravity.
// When the SLAM starts a new map, the walls of the old one (another frame) are given up.
//
// After every keyframe's fit the confirmed walls W_s, with their per-keyframe measurements, go out on the
// topic `walls` (for the plan integration). When the plan integration moves keyframes (plan_correction),
// or a loop the SLAM closed did (a view's loops_closed grew), the walls move with their best-supported
// keyframe; the plan faces it matched (wall_matches) are written
// with the walls. At the end, each wall is carried by how its best-supported keyframe moved between its
// fit and the final estimate (keyframe_poses, already in the trajectory's frame, the plan's when
// anchored; a keyframe the SLAM culled moves as its surviving neighbour) and written to `file`
// (walls.json) in the run folder.
//
// Keys: segmenter {type, classes, ...} (see segmenter.hpp), labels {..}, fit {..}, track {..},
// local_radius_m (see wall_detector.hpp), file, label_rate_hz (0 = every tracked frame),
// rescale_with_map (scale the walls with the SLAM's IMU rescalings; off).
#include <chrono>
#include <deque>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "core/error.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"
#include "core/pipeline/plan_correction_deltas.hpp"
#include "semantics/segmenter.hpp"
#include "semantics/wall_detector.hpp"
#include "semantics/walls_json.hpp"

namespace mvp {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

class WallDetectionModule : public Module {
 public:
  void configure(const ConfigNode& params) override {
    const ConfigNode segmenter = params.child("segmenter");
    segmenter_ = makeUnopenedSegmenter(segmenter, {"", std::filesystem::path(params.source()).parent_path().string()});
    detector_params_ = WallDetectorParams::fromConfig(params);
    file_ = params.get<std::string>("file", "walls.json");
    if (file_.empty() || std::filesystem::path(file_).has_parent_path()) {
      params.fail("file", "must be a file name in the run folder, got '" + file_ + "'");
    }
    label_rate_hz_ = params.getInRange<double>("label_rate_hz", 0.0, 0.0, 1000.0);
    rescale_with_map_ = params.get<bool>("rescale_with_map", false);
  }

  std::vector<PortSpec> inputs() const override {
    std::vector<PortSpec> ports{port<MapViewMessage>("map_view"), port<KeyFramePosesMessage>("keyframe_poses"),
                                port<PlanCorrectionMessage>("plan_correction", true),
                                port<WallMatchMessage>("wall_matches", true)};
    if (segmenter_->needsImages() || detector_params_.photometric.enabled) ports.push_back(port<ImageMessage>("image"));
    return ports;
  }

  std::vector<PortSpec> outputs() const override { return {port<WallsMessage>("walls")}; }

  void start(const RunContext& context) override {
    if (!context.rig) throw Error(name(), "", "wall_detection needs the rig");
    rig_ = context.rig;
    segmenter_->open(context.dataset_dir);
    output_path_ = (std::filesystem::path(context.output_dir) / file_).string();
    detector_ = std::make_unique<WallDetector>(detector_params_);
  }

  void process(const std::string& topic, const MessagePtr& message, Emitter& out) override {
    if (topic == "image") {
      keepImage(static_cast<const ImageMessage&>(*message));
    } else if (topic == "map_view") {
      follow(static_cast<const MapViewMessage&>(*message), out);
    } else if (topic == "plan_correction") {
      carry(static_cast<const PlanCorrectionMessage&>(*message));
    } else if (topic == "wall_matches") {
      const auto& match = static_cast<const WallMatchMessage&>(*message);
      matches_[match.wall] = match;
    } else {
      final_poses_ = std::static_pointer_cast<const KeyFramePosesMessage>(message);
    }
  }

  void finish(Emitter& /*out*/) override {
    std::vector<TrackedWall> walls;
    if (final_poses_ && map_ && final_poses_->map != *map_) {
      walls_given_up_ += detector_->tracker().walls().size();  // the SLAM ended in a map the walls are not in
    } else {
      walls = finalWalls();
    }
    for (const TrackedWall& wall : walls) confirmed_ += wall.state == WallState::Confirmed;
    writeWallsJson(output_path_, walls, matches_, keyframe_stamps_s_);
    walls_written_ = walls.size();
  }

  nlohmann::json report() const override {
    return {{"file", file_},
            {"frames_labelled", frames_labelled_},
            {"frames_before_gravity", frames_before_gravity_},
            {"observations_labelled", observations_labelled_},
            {"label_images_missing", label_images_missing_},
            {"keyframes_fitted", keyframes_fitted_},
            {"fits", fits_},
            {"fits_seen_through", detector_ ? detector_->fitsSeenThrough() : 0},
            {"walls_rejected_seen_through", detector_ ? detector_->wallsRejected() : 0},
            {"walls_rejected_crossing", detector_ ? detector_->wallsCrossingStronger() : 0},
            {"walls_split_at_doorways", detector_ ? detector_->wallsSplitAtDoorways() : 0},
            {"walls_trimmed_at_open_ends", detector_ ? detector_->wallsTrimmedAtOpenEnds() : 0},
            {"fits_photo_judged", detector_ ? detector_->fitsPhotoJudged() : 0},
            {"fits_photo_dropped", detector_ ? detector_->fitsPhotoDropped() : 0},
            {"fits_photo_cut", detector_ ? detector_->fitsPhotoCut() : 0},
            {"local_points_per_keyframe", keyframes_fitted_ ? static_cast<double>(local_points_) / keyframes_fitted_ : 0.0},
            {"wall_points_per_keyframe", keyframes_fitted_ ? static_cast<double>(wall_points_) / keyframes_fitted_ : 0.0},
            {"walls_written", walls_written_},
            {"walls_confirmed", confirmed_},
            {"walls_given_up_with_their_map", walls_given_up_},
            {"walls_not_carried", walls_not_carried_},
            {"carried_through_loops", loop_carries_},
            {"carried_through_rescales", rescale_carries_},
            {"time_labels_s", time_labels_s_},
            {"time_fitting_s", time_fitting_s_}};
  }

 private:
  // A model segments pixels, the photometric check samples them: the images wait here for the map_view
  // of their frame, which comes after them.
  void keepImage(const ImageMessage& image) {
    images_[{image.t_ns, image.camera}] = image.image;
    while (images_.size() > 8 * rig_->cameras.size()) images_.erase(images_.begin());
  }

  void follow(const MapViewMessage& view, Emitter& out) {
    if (!view.inertial) {
      ++frames_before_gravity_;
      return;
    }
    if (map_ && view.map != *map_) {
      walls_given_up_ += detector_->tracker().walls().size();
      detector_ = std::make_unique<WallDetector>(detector_params_);
      fit_poses_.clear();
      photo_views_.clear();
    }
    if (!map_ || view.map != *map_) map_scale_seen_ = view.map_scale;
    map_ = view.map;
    if (rescale_with_map_ && view.map_scale != map_scale_seen_) {
      rescale(view.map_scale / map_scale_seen_);
      map_scale_seen_ = view.map_scale;
    }
    if (view.keyframe && view.loops_closed > loops_seen_) carryThroughLoops(view);
    detector_->mergePoints(view.merged_points);
    if (label_rate_hz_ <= 0.0 || !last_labelled_ || view.t - *last_labelled_ >= 0.9 / label_rate_hz_) {
      label(view);
      last_labelled_ = view.t;
    }
    if (view.keyframe) {
      fit(view);
      emitConfirmed(view, out);
    }
  }

  void emitConfirmed(const MapViewMessage& view, Emitter& out) const {
    auto message = std::make_shared<WallsMessage>();
    message->t = view.t;
    message->map = view.map;
    message->keyframe = *view.keyframe;
    for (const TrackedWall* wall : detector_->tracker().confirmed()) {
      ConfirmedWall confirmed{wall->id, wall->plane.normal(), wall->plane.distance, wall->p0, wall->p1, {}};
      for (const WallMeasurement& m : wall->measurements) confirmed.measurements.push_back({m.keyframe, m.normal_body, m.distance_body});
      message->walls.push_back(std::move(confirmed));
    }
    if (!message->walls.empty()) out.emit("walls", message);
  }

  void carry(const PlanCorrectionMessage& correction) {
    if (!map_ || correction.map != *map_) return;
    std::vector<std::uint64_t> keyframes;
    for (const auto& [id, pose] : fit_poses_) keyframes.push_back(id);
    const std::map<std::uint64_t, SE3> deltas = keyframeDeltas(correction, keyframes);
    detector_->carry(deltas);
    for (const auto& [id, delta] : deltas) fit_poses_[id] = delta * fit_poses_[id];
  }

  // A loop closed since the last keyframe view moved keyframes all over the map: each wall follows its
  // best-supported keyframe, as after a plan correction, so what goes to the association is in the
  // corrected frame (walls away from the rig are not refitted).
  void carryThroughLoops(const MapViewMessage& view) {
    loops_seen_ = view.loops_closed;
    const std::map<std::uint64_t, SE3> deltas = motionsTo({view.keyframe_poses.begin(), view.keyframe_poses.end()});
    detector_->carry(deltas);
    for (const auto& [id, delta] : deltas) fit_poses_[id] = delta * fit_poses_[id];
    ++loop_carries_;
  }

  // An IMU refinement rescaled the map about its origin: the walls and the keyframe poses of their fits
  // scale with it (`rescale_with_map`). The first plan correction waits for the last refinement and
  // otherwise takes the walls seen before it at the old scale (the demo's 1.1 % at 22 s: 4-5 cm on a
  // wall 4 m off). Off by default: on the suite it helped the demo and two clips and cost three runs more
  // (docs/walls.md, "Walls through the IMU's rescalings").
  void rescale(double scale) {
    detector_->rescale(scale);
    for (auto& [id, pose] : fit_poses_) pose = SE3(pose.rotation(), scale * pose.translation());
    ++rescale_carries_;
  }

  // How each fitted keyframe moved from its fit to `now`. One the SLAM has culled since moves as the
  // latest surviving keyframe before it did (the first surviving one after it, if none is before): walls
  // are carried by their best-supported keyframe, and a long stand makes many keyframes the SLAM later
  // culls as redundant (floor_4: the core's 4.5 m wall, fitted from such a stand, was not carried and
  // missing from walls.json).
  std::map<std::uint64_t, SE3> motionsTo(const std::map<std::uint64_t, SE3>& now) const {
    std::map<std::uint64_t, SE3> surviving;
    for (const auto& [id, pose] : fit_poses_) {
      const auto moved = now.find(id);
      if (moved != now.end()) surviving[id] = moved->second * pose.inverse();
    }
    if (surviving.empty()) return surviving;
    std::map<std::uint64_t, SE3> deltas;
    for (const auto& [id, pose] : fit_poses_) {
      const SE3* before = latestMotionAtOrBefore(surviving, id);
      deltas[id] = before ? *before : surviving.begin()->second;
    }
    return deltas;
  }

  void label(const MapViewMessage& view) {
    const auto started = Clock::now();
    std::vector<LabelledObservation> labelled;
    for (std::size_t c = 0; c < view.stamps_ns.size() && c < rig_->cameras.size(); ++c) {
      if (view.stamps_ns[c] < 0) continue;
      cv::Mat image;
      if (segmenter_->needsImages()) {
        const auto it = images_.find({view.stamps_ns[c], static_cast<int>(c)});
        if (it == images_.end()) continue;
        image = it->second;
      }
      const cv::Mat labels = segmenter_->segment(c, view.stamps_ns[c], image);
      if (labels.empty()) {
        ++label_images_missing_;
        continue;
      }
      const Eigen::Vector3d camera_w = (view.T_world_imu * rig_->cameras[c].T_imu_cam).translation();
      for (const MapViewObservation& o : view.observations) {
        if (o.camera != static_cast<int>(c)) continue;
        const SemanticClass label = segmenter_->classAt(labels, static_cast<int>(std::lround(o.pixel.x())),
                                                        static_cast<int>(std::lround(o.pixel.y())));
        labelled.push_back({o.point, o.position_w, camera_w, o.normal_w, label});
      }
    }
    detector_->observe(labelled);
    observations_labelled_ += labelled.size();
    ++frames_labelled_;
    time_labels_s_ += secondsSince(started);
  }

  void fit(const MapViewMessage& view) {
    const auto started = Clock::now();
    std::vector<MapPointPosition> points;
    points.reserve(view.local_points.size());
    for (const MapViewPoint& p : view.local_points) points.push_back({p.point, p.position_w, p.normal_w});
    // The keyframe's own sight lines (its frame's matched points) for the occlusion check.
    std::vector<SightLine> sight_lines;
    sight_lines.reserve(view.observations.size());
    for (const MapViewObservation& o : view.observations) {
      if (o.camera < 0 || static_cast<std::size_t>(o.camera) >= rig_->cameras.size()) continue;
      const SE3 T_world_cam = view.T_world_keyframe * rig_->cameras[static_cast<std::size_t>(o.camera)].T_imu_cam;
      sight_lines.push_back({T_world_cam.translation(), o.position_w});
    }
    std::optional<PhotoView> photo;
    std::vector<const PhotoView*> recent;
    if (detector_params_.photometric.enabled) {
      photo = photoView(view, sight_lines);
      followKeyframes(view);
      for (const PhotoView& earlier : photo_views_) recent.push_back(&earlier);
    }
    fits_ += detector_->keyframe(*view.keyframe, view.T_world_keyframe, view.T_world_keyframe.translation(), points,
                                 sight_lines, photo ? &*photo : nullptr, recent).size();
    if (photo) {
      photo_views_.push_back(std::move(*photo));
      while (photo_views_.size() > static_cast<std::size_t>(detector_params_.photometric.window_keyframes)) photo_views_.pop_front();
    }
    local_points_ += points.size();
    for (const MapPointPosition& p : points) wall_points_ += detector_->isWallPoint(p.point);
    fit_poses_[*view.keyframe] = view.T_world_keyframe;
    keyframe_stamps_s_[*view.keyframe] = view.t - rig_->cameras.front().time_shift_s;  // the trajectory's clock
    ++keyframes_fitted_;
    time_fitting_s_ += secondsSince(started);
  }

  // The keyframe's smoothed images, camera by camera, with what it saw (its frame's sight lines).
  PhotoView photoView(const MapViewMessage& view, std::vector<SightLine> sight_lines) const {
    PhotoView photo{*view.keyframe, view.T_world_keyframe, {}, std::move(sight_lines)};
    for (std::size_t c = 0; c < rig_->cameras.size(); ++c) {
      const RigCamera& camera = rig_->cameras[c];
      PhotoCamera photo_camera{camera.model, camera.T_imu_cam, camera.valid_mask, {}};
      if (c < view.stamps_ns.size()) {
        const auto it = images_.find({view.stamps_ns[c], static_cast<int>(c)});
        if (it != images_.end()) photo_camera.image = photoImage(it->second, detector_params_.photometric);
      }
      photo.cameras.push_back(std::move(photo_camera));
    }
    return photo;
  }

  // The earlier keyframes' images at their current poses (the local BA moved them since, as it moved
  // the points the fits use); one the SLAM culled keeps its last pose: its images are as good.
  void followKeyframes(const MapViewMessage& view) {
    const std::map<std::uint64_t, SE3> now(view.keyframe_poses.begin(), view.keyframe_poses.end());
    for (PhotoView& earlier : photo_views_) {
      const auto it = now.find(earlier.keyframe);
      if (it != now.end()) earlier.T_world_body = it->second;
    }
  }

  // Each wall moved with its best-supported keyframe from the fit to the final estimate.
  std::vector<TrackedWall> finalWalls() {
    const std::vector<TrackedWall>& tracked = detector_->tracker().walls();
    if (!final_poses_) return tracked;
    const std::map<std::uint64_t, SE3> deltas = motionsTo({final_poses_->T_world_imu.begin(), final_poses_->T_world_imu.end()});
    std::vector<TrackedWall> walls;
    for (const TrackedWall& wall : tracked) {
      const auto delta = deltas.find(bestMeasurement(wall).keyframe);
      if (delta == deltas.end()) {
        ++walls_not_carried_;
        continue;
      }
      walls.push_back(movedBy(wall, delta->second));
    }
    return walls;
  }

  std::unique_ptr<Segmenter> segmenter_;
  WallDetectorParams detector_params_;
  std::string file_;
  double label_rate_hz_ = 0.0;
  bool rescale_with_map_ = false;

  const Rig* rig_ = nullptr;
  std::string output_path_;
  std::unique_ptr<WallDetector> detector_;
  std::optional<std::uint64_t> map_;
  std::optional<double> last_labelled_;
  std::map<std::pair<std::int64_t, int>, cv::Mat> images_;  // (stamp, camera), oldest first
  std::map<std::uint64_t, SE3> fit_poses_;  // keyframe -> its pose when its walls were fitted
  std::deque<PhotoView> photo_views_;        // the last keyframes' images, for the photometric check
  std::size_t loops_seen_ = 0;    // the SLAM's loop corrections the walls were carried through
  std::size_t loop_carries_ = 0;
  double map_scale_seen_ = 1.0;  // the map's scale (MapViewMessage::map_scale) the walls are at
  std::size_t rescale_carries_ = 0;
  std::map<std::uint64_t, double> keyframe_stamps_s_;  // keyframe -> its cam0 stamp
  std::shared_ptr<const KeyFramePosesMessage> final_poses_;
  std::map<int, WallMatchMessage> matches_;  // wall id -> the plan face the plan integration matched

  std::size_t frames_labelled_ = 0, frames_before_gravity_ = 0, observations_labelled_ = 0, label_images_missing_ = 0;
  std::size_t keyframes_fitted_ = 0, fits_ = 0, local_points_ = 0, wall_points_ = 0, walls_written_ = 0, confirmed_ = 0, walls_given_up_ = 0, walls_not_carried_ = 0;
  double time_labels_s_ = 0.0, time_fitting_s_ = 0.0;
};

}  // namespace

MVP_REGISTER_MODULE(WallDetectionModule, "wall_detection");

}  // namespace mvp
