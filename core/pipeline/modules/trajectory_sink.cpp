// Pipeline sink `trajectory_sink`: writes the estimated trajectory as the pose of one rig camera (cam0 by
// default: the Hilti convention) in the world/plan frame, TUM format, sorted by time.
#include <algorithm>
#include <filesystem>

#include "core/io/tum.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"

namespace mvp {
namespace {

class TrajectorySink : public Module {
 public:
  void configure(const ConfigNode& params) override {
    file_ = params.get<std::string>("file", "trajectory.tum");
    camera_ = params.getInRange<int>("camera", 0, 0, 16);
  }

  std::vector<PortSpec> inputs() const override { return {port<PoseMessage>("pose")}; }

  void start(const RunContext& context) override {
    if (!context.rig || static_cast<std::size_t>(camera_) >= context.rig->cameras.size()) {
      throw Error(name(), "", "trajectory_sink: the rig has no camera " + std::to_string(camera_));
    }
    T_body_cam_ = context.rig->T_body_imu * context.rig->cameras[camera_].T_imu_cam;
    path_ = (std::filesystem::path(context.output_dir) / file_).string();
  }

  void process(const std::string& /*topic*/, const MessagePtr& message, Emitter& /*out*/) override {
    const auto& pose = static_cast<const PoseMessage&>(*message);
    poses_.push_back({pose.t, pose.T_world_body * T_body_cam_});
  }

  void finish(Emitter& /*out*/) override {
    std::stable_sort(poses_.begin(), poses_.end(),
                     [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
    // A pose given twice for one stamp keeps the last estimate.
    std::vector<StampedPose> unique;
    for (const StampedPose& pose : poses_) {
      if (!unique.empty() && unique.back().t == pose.t) {
        unique.back() = pose;
      } else {
        unique.push_back(pose);
      }
    }
    writeTum(path_, unique);
    written_ = unique.size();
  }

  nlohmann::json report() const override { return {{"poses_written", written_}, {"file", file_}}; }

 private:
  std::string file_;
  int camera_ = 0;
  SE3 T_body_cam_;
  std::string path_;
  std::vector<StampedPose> poses_;
  std::size_t written_ = 0;
};

}  // namespace

MVP_REGISTER_MODULE(TrajectorySink, "trajectory_sink");

}  // namespace mvp
