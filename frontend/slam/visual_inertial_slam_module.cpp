// Pipeline module `visual_inertial_slam`: feeds VisualInertialSlam with rig frames assembled from the
// image topic and with the IMU, and writes the trajectory of every frame and the map.
//
// Frames: images of the used cameras whose stamps lie within `frame_tolerance_s` form one rig frame; a
// frame is processed once all its cameras arrived (or a later frame started) and the IMU covers it. With
// `tracking_rate_hz` caps the rate of the frames given to the SLAM (the budget option; 0 = every
// frame): a frame is tracked when at least 0.9 / rate has passed since the last tracked one. The poses of
// the others are interpolated between their tracked neighbours (slerp and linear position).
//
// Output: poses are emitted at the end of the run from the final keyframe estimates (ORB-SLAM3's way of
// writing a trajectory: each frame relative to its reference keyframe), in the plan frame when the
// dataset has init_pose.tum (a yaw + translation that puts cam0 on it at its time; the SLAM world is
// gravity-aligned already), else in the SLAM world frame. The same anchor is also kept online, at every
// keyframe past that time once the IMU is initialized, and published with the map views; when the plan
// integration has corrected the map (topic plan_correction), that online anchor is kept at the end, since
// the corrections already put the map on the plan and re-anchoring to the one init pose would undo them. Frames the SLAM has no pose for (before its
// map, lost, or in a map given up) are dead-reckoned from the nearest keyframe of the final map. map.ply
// holds the points, coloured by the camera that created them.
#include <filesystem>
#include <fstream>
#include <map>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"
#include "frontend/slam/visual_inertial_slam.hpp"

namespace mvp {
namespace {

// A frame this close to init_pose.tum's time anchors the trajectory.
constexpr double kAnchorTolerance_s = 0.5;

class VisualInertialSlamModule : public Module {
 public:
  void configure(const ConfigNode& params) override {
    params_ = VisualInertialSlamParams::fromConfig(params.child("slam", true));
    frame_tolerance_s_ = params.getInRange<double>("frame_tolerance_s", 0.005, 0.0, 1.0);
    tracking_rate_hz_ = params.getInRange<double>("tracking_rate_hz", 0.0, 0.0, 1000.0);
    write_map_ = params.get<bool>("write_map", true);
  }

  std::vector<PortSpec> inputs() const override {
    return {port<ImuMessage>("imu"), port<ImageMessage>("image"), feedbackPort<PlanCorrectionMessage>("plan_correction")};
  }
  std::vector<PortSpec> outputs() const override {
    return {port<PoseMessage>("pose"), port<MapViewMessage>("map_view"), port<KeyFramePosesMessage>("keyframe_poses")};
  }

  void start(const RunContext& context) override {
    if (!context.rig || context.rig->cameras.empty()) throw Error(name(), "", "visual_inertial_slam: the rig has no camera");
    rig_ = context.rig;
    params_.parallel_extraction = !context.deterministic;
    params_.mapping_thread = !context.deterministic;
    slam_ = std::make_unique<VisualInertialSlam>(*rig_, params_);
    used_ = params_.cameras;
    if (used_.empty()) {
      for (std::size_t c = 0; c < rig_->cameras.size(); ++c) used_.push_back(static_cast<int>(c));
    }
    time_shift_s_ = rig_->cameras.front().time_shift_s;
    init_pose_ = context.init_pose;
    output_dir_ = context.output_dir;
  }

  void process(const std::string& topic, const MessagePtr& message, Emitter& out) override {
    if (topic == "imu") {
      slam_->addImu(static_cast<const ImuMessage&>(*message).sample);
    } else if (topic == "plan_correction") {
      const auto& correction = static_cast<const PlanCorrectionMessage&>(*message);
      slam_->applyPlanCorrection(correction);
      // From now on the map is on the plan through the anchor the integration used.
      if (online_anchor_ && online_anchor_->second == correction.map) online_anchor_->first = Pose4Dof::fromSE3(correction.T_plan_world);
      ++plan_corrections_received_;
      return;
    } else {
      addImage(static_cast<const ImageMessage&>(*message));
    }
    processReadyFrames(false, out);
  }

  void finish(Emitter& out) override {
    processReadyFrames(true, out);
    slam_->waitForMapping();
    dropped_ += pending_.size();
    emitTrajectory(out);
    emitKeyFramePoses(out);
    if (write_map_) writeMap();
  }

  nlohmann::json report() const override {
    nlohmann::json r = slam_ ? slam_->statistics() : nlohmann::json::object();
    r["poses"] = poses_;
    r["frames_without_pose"] = without_pose_;
    r["frames_dead_reckoned_at_output"] = propagated_;
    r["frames_dropped"] = dropped_;
    r["tracking_rate_hz"] = tracking_rate_hz_;
    r["frames_given_to_slam"] = tracked_index_.size();
    r["output"] = "every frame, from the final keyframe estimates at the end of the run";
    r["anchor"] = anchor_;
    // Maps left in the Atlas: each reset starts one, each merge joins one back.
    r["maps"] = slam_ ? 1 + r.value("map_resets", 0) - r.value("maps_merged", 0) : 0;
    r["keyframes"] = r.value("keyframes_in_map", 0);
    return r;
  }

 private:
  struct PendingFrame {
    double t_cam;
    std::vector<cv::Mat> images;
    std::vector<std::int64_t> stamps_ns;
    std::size_t arrived = 0;
  };

  void addImage(const ImageMessage& image) {
    if (std::find(used_.begin(), used_.end(), image.camera) == used_.end()) return;
    if (image.image.empty()) throw Error(name(), "", "visual_inertial_slam needs decoded images (decode_images: true)");
    for (auto& [key, frame] : pending_) {
      if (std::abs(frame.t_cam - image.t) <= frame_tolerance_s_) {
        frame.images[static_cast<std::size_t>(image.camera)] = image.image;
        frame.stamps_ns[static_cast<std::size_t>(image.camera)] = image.t_ns;
        ++frame.arrived;
        return;
      }
    }
    if (!times_.empty() && image.t <= times_.back()) {
      ++dropped_;  // older than a frame already processed
      return;
    }
    PendingFrame frame{image.t, std::vector<cv::Mat>(rig_->cameras.size()), std::vector<std::int64_t>(rig_->cameras.size(), -1), 1};
    frame.images[static_cast<std::size_t>(image.camera)] = image.image;
    frame.stamps_ns[static_cast<std::size_t>(image.camera)] = image.t_ns;
    pending_.emplace(image.t, std::move(frame));
  }

  void processReadyFrames(bool at_end, Emitter& out) {
    while (!pending_.empty()) {
      auto it = pending_.begin();
      const bool complete = it->second.arrived >= used_.size() || pending_.size() > 1 || at_end;
      const double t_imu = it->second.t_cam + time_shift_s_;
      if (!complete || slam_->imuLatest() < t_imu) return;
      const std::size_t index = times_.size();
      times_.push_back(it->second.t_cam);
      const bool due = tracking_rate_hz_ <= 0.0 || tracked_index_.empty() ||
                       it->second.t_cam - times_[tracked_index_.back()] >= 0.9 / tracking_rate_hz_;
      if (due) {
        slam_->processFrame(t_imu, it->second.images);
        tracked_index_.push_back(index);
        std::shared_ptr<MapViewMessage> view = slam_->takeMapView();
        if (view && view->keyframe) fixOnlineAnchor(it->second.t_cam);
        if (view) {
          view->stamps_ns = it->second.stamps_ns;
          view->plan_corrections_received = plan_corrections_received_;
          if (online_anchor_ && online_anchor_->second == view->map) view->T_plan_world = online_anchor_->first.toSE3();
          out.emit("map_view", view);
        }
      }
      pending_.erase(it);
    }
  }

  // The anchor of the current map once it is inertial (before that its world is neither gravity-aligned
  // nor metric) and past the anchoring time, from the current estimate of the frames at that time: it
  // follows the inertial refinements until the plan integration's first correction, then stays.
  void fixOnlineAnchor(double t_cam) {
    if (!init_pose_ || t_cam < init_pose_->t || !slam_->inertialInitialized()) return;
    if (online_anchor_ && (plan_corrections_received_ > 0 || online_anchor_->second != slam_->map().id())) return;
    std::vector<std::optional<SE3>> poses(times_.size());
    for (std::size_t k = 0; k < tracked_index_.size(); ++k) {
      if (std::abs(times_[tracked_index_[k]] - init_pose_->t) <= kAnchorTolerance_s) poses[tracked_index_[k]] = slam_->framePose(k);
    }
    if (const std::optional<Pose4Dof> anchor = anchorCorrection(poses)) online_anchor_.emplace(*anchor, slam_->map().id());
  }

  // The 4-DoF correction that puts cam0 at the anchoring time on init_pose.tum.
  std::optional<Pose4Dof> anchorCorrection(const std::vector<std::optional<SE3>>& poses) {
    if (!init_pose_) return std::nullopt;
    std::optional<std::size_t> nearest;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (!poses[i]) continue;
      if (!nearest || std::abs(times_[i] - init_pose_->t) < std::abs(times_[*nearest] - init_pose_->t)) nearest = i;
    }
    if (!nearest || std::abs(times_[*nearest] - init_pose_->t) > kAnchorTolerance_s) return std::nullopt;
    const SE3 T_world_cam0 = *poses[*nearest] * rig_->cameras.front().T_imu_cam;
    const Pose4Dof estimate = Pose4Dof::fromSE3(T_world_cam0);
    const Pose4Dof target = Pose4Dof::fromSE3(init_pose_->pose);
    return target.compose(estimate.inverse());
  }

  void emitTrajectory(Emitter& out) {
    // Tracked frames from the SLAM; the frames in between (tracking_rate_hz below the frame rate) interpolated.
    std::vector<std::optional<SE3>> poses(times_.size());
    for (std::size_t k = 0; k < tracked_index_.size(); ++k) {
      poses[tracked_index_[k]] = slam_->framePose(k);
      if (poses[tracked_index_[k]]) continue;
      poses[tracked_index_[k]] = slam_->propagatedPose(slam_->frameTime(k));
      if (poses[tracked_index_[k]]) ++propagated_;
    }
    fillBetweenTracked(&poses);
    std::optional<Pose4Dof> anchor = anchorCorrection(poses);
    anchor_ = anchor ? "init_pose" : (init_pose_ ? "init_pose not reached: SLAM world frame" : "SLAM world frame");
    if (online_anchor_ && online_anchor_->second == slam_->map().id() && slam_->planCorrectionsApplied() > 0) {
      anchor = online_anchor_->first;
      anchor_ = "init_pose, fixed online (the plan integration corrected the map)";
    }
    correction_ = anchor.value_or(Pose4Dof());
    const SE3 T_imu_body = rig_->T_body_imu.inverse();
    for (std::size_t i = 0; i < times_.size(); ++i) {
      if (!poses[i]) {
        ++without_pose_;
        continue;
      }
      auto pose = std::make_shared<PoseMessage>();
      pose->t = times_[i];
      pose->T_world_body = applyCorrection(correction_, *poses[i]) * T_imu_body;
      out.emit("pose", pose);
      ++poses_;
    }
  }

  // Linear interpolation of position and slerp of rotation between the tracked frames around each
  // untracked one (a capped tracking rate only).
  void fillBetweenTracked(std::vector<std::optional<SE3>>* poses) const {
    for (std::size_t k = 0; k + 1 < tracked_index_.size(); ++k) {
      const std::size_t a = tracked_index_[k], b = tracked_index_[k + 1];
      if (!(*poses)[a] || !(*poses)[b]) continue;
      for (std::size_t i = a + 1; i < b; ++i) {
        const double s = (times_[i] - times_[a]) / (times_[b] - times_[a]);
        const Eigen::Quaterniond q = (*poses)[a]->quaternion().slerp(s, (*poses)[b]->quaternion());
        const Eigen::Vector3d p = (1 - s) * (*poses)[a]->translation() + s * (*poses)[b]->translation();
        (*poses)[i] = SE3(q.toRotationMatrix(), p);
      }
    }
  }

  // The final map's keyframes in the trajectory's frame, for modules that followed the map (walls).
  void emitKeyFramePoses(Emitter& out) const {
    auto poses = std::make_shared<KeyFramePosesMessage>();
    const Map& map = slam_->map();
    poses->map = map.id();
    for (const auto& [id, kf] : map.keyFrames()) poses->T_world_imu.emplace_back(id, applyCorrection(correction_, kf.T_world_imu));
    if (!times_.empty()) poses->t = times_.back() + time_shift_s_;
    out.emit("keyframe_poses", poses);
  }

  void writeMap() const {
    const std::filesystem::path path = std::filesystem::path(output_dir_) / "map.ply";
    const Map& map = slam_->map();
    std::ofstream file(path);
    if (!file) throw Error(path.string(), "", "cannot write the map");
    file << "ply\nformat ascii 1.0\nelement vertex " << map.mapPoints().size()
         << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
            "property uchar blue\nproperty uchar camera\nend_header\n";
    static const int kColours[4][3] = {{230, 60, 40}, {40, 110, 230}, {40, 180, 60}, {200, 160, 20}};
    const SE3 correction = correction_.toSE3();
    for (const auto& [id, point] : map.mapPoints()) {
      const Eigen::Vector3d p = correction * point.position;
      const int* colour = kColours[point.creatingCamera() % 4];
      file << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << colour[0] << ' ' << colour[1] << ' ' << colour[2] << ' '
           << point.creatingCamera() << '\n';
    }
  }

  VisualInertialSlamParams params_;
  double frame_tolerance_s_ = 0.005;
  double tracking_rate_hz_ = 0.0;
  bool write_map_ = true;

  const Rig* rig_ = nullptr;
  std::unique_ptr<VisualInertialSlam> slam_;
  std::vector<int> used_;
  double time_shift_s_ = 0.0;
  std::optional<StampedPose> init_pose_;
  std::string output_dir_;

  std::map<double, PendingFrame> pending_;
  std::vector<double> times_;               // camera clock, every frame in order
  std::vector<std::size_t> tracked_index_;  // the frames given to the SLAM, in its order
  Pose4Dof correction_;
  std::optional<std::pair<Pose4Dof, std::uint64_t>> online_anchor_;  // and the map it is for
  std::string anchor_ = "none";
  std::size_t plan_corrections_received_ = 0;
  std::size_t poses_ = 0, without_pose_ = 0, dropped_ = 0, propagated_ = 0;
};

}  // namespace

MVP_REGISTER_MODULE(VisualInertialSlamModule, "visual_inertial_slam");

}  // namespace mvp
