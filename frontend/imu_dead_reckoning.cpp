// Pipeline module `imu_dead_reckoning`: pure IMU strapdown navigation from an anchor pose, one pose per
// image of one camera. It is the honest lower baseline every visual method must beat: no vision, no
// bias estimation beyond what the configuration gives, so its error grows roughly with t^3.
//
// Anchor: the dataset's init_pose.tum (cam0 in the plan frame at the anchoring time, the Hilti
// convention), or, without one, a gravity-aligned frame at the first image (yaw 0, origin at the IMU),
// levelled from the mean accelerometer reading over a short window. Frames before the anchor are filled
// by integrating backwards from it.
#include <deque>
#include <spdlog/spdlog.h>

#include "core/geometry/gravity.hpp"
#include "core/geometry/so3.hpp"
#include "core/imu_strapdown.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"

namespace mvp {
namespace {

Eigen::Vector3d vector3(const std::vector<double>& values, const ConfigNode& params, const std::string& key) {
  if (values.size() != 3) params.fail(key, "expected a list of 3 numbers");
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

class ImuDeadReckoning : public Module {
 public:
  void configure(const ConfigNode& params) override {
    const std::string anchor = params.get<std::string>("anchor", "auto");
    if (anchor == "auto") {
      anchor_mode_ = AnchorMode::kAuto;
    } else if (anchor == "init_pose") {
      anchor_mode_ = AnchorMode::kInitPose;
    } else if (anchor == "gravity") {
      anchor_mode_ = AnchorMode::kGravity;
    } else {
      params.fail("anchor", "expected auto, init_pose or gravity, got '" + anchor + "'");
    }
    camera_ = params.getInRange<int>("camera", 0, 0, 16);
    gravity_ = Eigen::Vector3d(0, 0, -params.getInRange<double>("gravity", 9.81, 9.0, 10.5));
    bias_.gyro = vector3(params.get<std::vector<double>>("gyro_bias", {0, 0, 0}), params, "gyro_bias");
    bias_.accel = vector3(params.get<std::vector<double>>("accel_bias", {0, 0, 0}), params, "accel_bias");
    initial_velocity_ =
        vector3(params.get<std::vector<double>>("initial_velocity", {0, 0, 0}), params, "initial_velocity");
    levelling_window_s_ = params.getInRange<double>("levelling_window_s", 0.5, 0.01, 10.0);
  }

  std::vector<PortSpec> inputs() const override {
    return {port<ImuMessage>("imu"), port<ImageMessage>("image")};
  }
  std::vector<PortSpec> outputs() const override { return {port<PoseMessage>("pose")}; }

  void start(const RunContext& context) override {
    if (!context.rig || static_cast<std::size_t>(camera_) >= context.rig->cameras.size()) {
      throw Error(name(), "", "imu_dead_reckoning: the rig has no camera " + std::to_string(camera_));
    }
    const RigCamera& camera = context.rig->cameras[camera_];
    time_shift_s_ = camera.time_shift_s;
    T_imu_body_ = context.rig->T_body_imu.inverse();
    if (anchor_mode_ == AnchorMode::kInitPose && !context.init_pose) {
      throw Error(context.dataset_dir, "", "imu_dead_reckoning: anchor 'init_pose' needs init_pose.tum in the dataset");
    }
    if (anchor_mode_ != AnchorMode::kGravity && context.init_pose) {
      // init_pose.tum is the pose of cam0; the anchor is the IMU pose at the same instant.
      const RigCamera& cam0 = context.rig->cameras.front();
      const SE3 T_world_imu = context.init_pose->pose * cam0.T_imu_cam.inverse();
      anchor_t_imu_ = context.init_pose->t + cam0.time_shift_s;
      anchor_state_.R_world_imu = T_world_imu.rotation();
      anchor_state_.p_world = T_world_imu.translation();
      anchor_state_.v_world = initial_velocity_;
      anchor_mode_ = AnchorMode::kInitPose;
      used_anchor_ = "init_pose";
    } else {
      anchor_mode_ = AnchorMode::kGravity;
      used_anchor_ = "gravity";
    }
  }

  void process(const std::string& topic, const MessagePtr& message, Emitter& out) override {
    if (topic == "imu") {
      onImu(static_cast<const ImuMessage&>(*message).sample, out);
    } else {
      const auto& image = static_cast<const ImageMessage&>(*message);
      if (image.camera != camera_) return;
      onFrame(image.t, out);
    }
  }

  void finish(Emitter& /*out*/) override {
    if (!anchored_) {
      spdlog::warn("{}: the IMU data never reached the anchoring time; no poses", name());
    }
    dropped_frames_ += pending_.size();
    if (dropped_frames_ > 0) {
      spdlog::warn("{}: {} frames outside the IMU data got no pose", name(), dropped_frames_);
    }
  }

  nlohmann::json report() const override {
    return {{"anchor", used_anchor_}, {"poses", poses_}, {"frames_without_imu", dropped_frames_},
            {"initializer", "none"}, {"maps", 0}, {"keyframes", 0}};
  }

 private:
  enum class AnchorMode { kAuto, kInitPose, kGravity };
  struct Frame {
    double t_cam;
    double t_imu;
  };

  void onFrame(double t_cam, Emitter& out) {
    const Frame frame{t_cam, t_cam + time_shift_s_};
    if (anchor_mode_ == AnchorMode::kGravity && !anchor_t_set_) {
      anchor_t_imu_ = frame.t_imu;
      anchor_t_set_ = true;
    }
    if (anchored_ && frame.t_imu <= history_.back().sample.t) {
      emitFromHistory(frame, out);
      return;
    }
    pending_.push_back(frame);
  }

  void onImu(const ImuSample& sample, Emitter& out) {
    if (anchored_) {
      const Step& last = history_.back();
      history_.push_back({sample, propagate(last.state, last.sample, sample, bias_, gravity_)});
      while (history_.front().sample.t < sample.t - kHistoryS) history_.pop_front();
      while (!pending_.empty() && pending_.front().t_imu <= sample.t) {
        emitFromHistory(pending_.front(), out);
        pending_.pop_front();
      }
      return;
    }
    buffer_.push_back(sample);
    const double ready_at = anchor_mode_ == AnchorMode::kGravity ? anchor_t_imu_ + levelling_window_s_ : anchor_t_imu_;
    const bool anchor_known = anchor_mode_ == AnchorMode::kInitPose || anchor_t_set_;
    if (anchor_known && sample.t >= ready_at && buffer_.size() >= 2) anchor(out);
  }

  // Levels the anchor from the mean specific force over the window, each sample rotated back into the
  // anchor's IMU frame by the integrated gyro, so rotation during the window does not tilt the result.
  void levelFromGravity() {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R_anchor_imu = Eigen::Matrix3d::Identity();
    const ImuSample* previous = nullptr;
    int count = 0;
    for (const ImuSample& s : buffer_) {
      if (s.t < anchor_t_imu_ || s.t > anchor_t_imu_ + levelling_window_s_) continue;
      if (previous) R_anchor_imu *= so3::exp((0.5 * (previous->gyro + s.gyro) - bias_.gyro) * (s.t - previous->t));
      sum += R_anchor_imu * (s.accel - bias_.accel);
      previous = &s;
      ++count;
    }
    if (count == 0) throw Error(name(), "", "imu_dead_reckoning: no IMU samples to level from");
    anchor_state_.R_world_imu = gravityAlignedRotation(sum / count);
    anchor_state_.p_world.setZero();
    anchor_state_.v_world = initial_velocity_;
  }

  // Integrates the buffered samples backwards and forwards from the anchor, then switches to streaming.
  void anchor(Emitter& out) {
    if (anchor_mode_ == AnchorMode::kGravity) levelFromGravity();
    std::size_t k = 0;  // buffer_[k].t <= anchor < buffer_[k + 1].t
    while (k + 1 < buffer_.size() && buffer_[k + 1].t <= anchor_t_imu_) ++k;
    if (buffer_.front().t > anchor_t_imu_) {
      throw Error(name(), "", "imu_dead_reckoning: the IMU data starts after the anchoring time");
    }
    const ImuSample at_anchor = interpolateImu(buffer_[k], buffer_[std::min(k + 1, buffer_.size() - 1)], anchor_t_imu_);
    NavState anchored = anchor_state_;
    anchored.t = anchor_t_imu_;

    std::deque<Frame> before, after;
    for (const Frame& frame : pending_) (frame.t_imu < anchor_t_imu_ ? before : after).push_back(frame);
    pending_.clear();

    // Backwards: from the anchor down to the first sample, latest frame first.
    std::vector<std::pair<Frame, NavState>> backwards;
    NavState state = anchored;
    ImuSample at = at_anchor;
    for (std::size_t i = k + 1; i-- > 0;) {
      while (!before.empty() && before.back().t_imu >= buffer_[i].t) {
        backwards.emplace_back(before.back(), propagate(state, at, interpolateImu(at, buffer_[i], before.back().t_imu), bias_, gravity_));
        before.pop_back();
      }
      state = propagate(state, at, buffer_[i], bias_, gravity_);
      at = buffer_[i];
    }
    dropped_frames_ += before.size();
    for (auto it = backwards.rbegin(); it != backwards.rend(); ++it) emitPose(it->first, it->second, out);

    // Forwards through the rest of the buffer, then streaming.
    state = anchored;
    at = at_anchor;
    history_.push_back({at, state});
    for (std::size_t i = k + 1; i < buffer_.size(); ++i) {
      while (!after.empty() && after.front().t_imu <= buffer_[i].t) {
        emitPose(after.front(), propagate(state, at, interpolateImu(at, buffer_[i], after.front().t_imu), bias_, gravity_), out);
        after.pop_front();
      }
      state = propagate(state, at, buffer_[i], bias_, gravity_);
      at = buffer_[i];
      history_.push_back({at, state});
    }
    pending_ = std::move(after);
    buffer_.clear();
    buffer_.shrink_to_fit();
    anchored_ = true;
  }

  // Frames may arrive after later IMU samples (a bag is in recording order, and images are received
  // late): the pose comes from the integrated interval that holds the frame's time.
  void emitFromHistory(const Frame& frame, Emitter& out) {
    if (frame.t_imu < history_.front().sample.t) {
      ++dropped_frames_;
      return;
    }
    std::size_t i = history_.size() - 1;
    while (i > 0 && history_[i - 1].sample.t > frame.t_imu) --i;
    const Step& from = history_[i > 0 ? i - 1 : 0];
    const Step& to = history_[i];
    emitPose(frame, propagate(from.state, from.sample, interpolateImu(from.sample, to.sample, frame.t_imu), bias_, gravity_),
             out);
  }

  void emitPose(const Frame& frame, const NavState& state, Emitter& out) {
    auto pose = std::make_shared<PoseMessage>();
    pose->t = frame.t_cam;
    pose->T_world_body = state.pose() * T_imu_body_;
    pose->velocity_world = state.v_world;
    out.emit("pose", pose);
    ++poses_;
  }

  AnchorMode anchor_mode_ = AnchorMode::kAuto;
  int camera_ = 0;
  Eigen::Vector3d gravity_;
  ImuBias bias_;
  Eigen::Vector3d initial_velocity_;
  double levelling_window_s_ = 0.5;

  double time_shift_s_ = 0.0;
  SE3 T_imu_body_;
  double anchor_t_imu_ = 0.0;
  bool anchor_t_set_ = false;
  NavState anchor_state_;
  std::string used_anchor_;

  bool anchored_ = false;
  std::vector<ImuSample> buffer_;
  std::deque<Frame> pending_;
  struct Step {
    ImuSample sample;
    NavState state;  // at sample.t
  };
  static constexpr double kHistoryS = 2.0;  // how late a frame may arrive behind the IMU
  std::deque<Step> history_;
  std::size_t poses_ = 0;
  std::size_t dropped_frames_ = 0;
};

}  // namespace

MVP_REGISTER_MODULE(ImuDeadReckoning, "imu_dead_reckoning");

}  // namespace mvp
