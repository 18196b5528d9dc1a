// Pipeline source `simulator`: renders a scenario on the fly, so a run needs no dataset on disk. It emits
// the "imu" and "image" messages that `asl_source` emits when it replays the dataset `mvp_slam simulate`
// writes for the same scenario and seed: the same stamps (nanoseconds of the dataset clock), the same IMU
// values, the same image bytes, in the same IMU-clock order.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <spdlog/spdlog.h>

#include "core/io/asl_dataset.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"
#include "sim/dataset_writer.hpp"
#include "sim/scenario.hpp"
#include "sim/simulated_site.hpp"
#include "sim/simulation.hpp"
#include "sim/site_frames.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

class SimulatorSource : public SourceModule {
 public:
  void configure(const ConfigNode& params) override {
    const std::string scenario = params.get<std::string>("scenario");
    scenario_path_ = (fs::path(params.source()).parent_path() / scenario).lexically_normal().string();
    if (!fs::is_regular_file(scenario_path_)) params.fail("scenario", "no scenario file " + scenario_path_);
    if (params.has("seed")) seed_ = params.getInRange<long long>("seed", 0, 1LL << 62);
    if (params.has("duration_s")) duration_s_ = params.getInRange<double>("duration_s", 0.1, 1e6);
    render_images_ = params.get<bool>("render_images", true);
    threads_ = params.getInRange<int>("threads", 0, 0, 256);
  }

  std::vector<PortSpec> outputs() const override {
    return {port<ImuMessage>("imu"), port<ImageMessage>("image")};
  }

  std::optional<std::string> generateDataset(const std::string& run_dir) override {
    Scenario scenario = loadScenario(scenario_path_);
    if (seed_) scenario.seed = static_cast<std::uint64_t>(*seed_);
    if (duration_s_) scenario.duration_s = *duration_s_;
    const std::string dir = (fs::path(run_dir) / "simulated").string();
    fs::create_directories(dir);
    site_ = std::make_unique<SimulatedSite>(buildSimulatedSite(scenario, dir));
    writeSiteFiles(*site_, dir);
    if (render_images_) {
      RenderOptions options;
      options.threads = threads_;
      frames_renderer_ = std::make_unique<SiteFrames>(*site_, options);
    }
    spdlog::info("simulator: {} ({} frames, {:.1f} s), dataset files in {}", scenario.name,
                 site_->frame_times.size(), site_->frame_times.back() - site_->frame_times.front(), dir);
    return dir;
  }

  void start(const RunContext& context) override {
    const Rig& rig = *context.rig;
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
      for (std::size_t i = 0; i < site_->frame_times.size(); ++i) {
        const std::int64_t t_ns = toNanoseconds(site_->frame_times[i]);
        schedule_.push_back({t_ns * 1e-9 + rig.cameras[c].time_shift_s, static_cast<int>(c), i});
      }
    }
    for (std::size_t i = 0; i < site_->imu.samples.size(); ++i) {
      schedule_.push_back({nanosecondsToSeconds(toNanoseconds(site_->imu.samples[i].t)), -1, i});
    }
    // As asl_source: IMU first on equal times, then by camera index.
    std::stable_sort(schedule_.begin(), schedule_.end(), [](const Event& a, const Event& b) {
      if (a.t_imu != b.t_imu) return a.t_imu < b.t_imu;
      return a.camera < b.camera;
    });
    for (const RigCamera& camera : rig.cameras) rotated_.push_back(camera.rotate_180);
  }

  bool produce(Emitter& out) override {
    if (next_ >= schedule_.size()) return false;
    const Event& event = schedule_[next_++];
    if (event.camera < 0) {
      auto message = std::make_shared<ImuMessage>();
      message->sample = site_->imu.samples[event.index];
      message->sample.t = event.t_imu;
      message->t = message->sample.t;
      out.emit("imu", message);
    } else {
      emitImage(event, out);
    }
    return next_ < schedule_.size();
  }

  double progress() const override {
    return schedule_.empty() ? 1.0 : static_cast<double>(next_) / static_cast<double>(schedule_.size());
  }
  double sequenceDuration() const override {
    return toNanoseconds(site_->frame_times.back()) * 1e-9 - toNanoseconds(site_->frame_times.front()) * 1e-9;
  }
  std::size_t framesProduced() const override { return frames_; }

  nlohmann::json report() const override {
    return {{"frames", frames_}, {"imu_samples", site_ ? site_->imu.samples.size() : 0}, {"scenario", scenario_path_}};
  }

 private:
  struct Event {
    double t_imu;  // time on the IMU clock
    int camera;    // -1 for an IMU sample
    std::size_t index;
  };

  void emitImage(const Event& event, Emitter& out) {
    auto message = std::make_shared<ImageMessage>();
    message->camera = event.camera;
    message->t_ns = toNanoseconds(site_->frame_times[event.index]);
    message->t = message->t_ns * 1e-9;
    message->index = event.index;
    if (frames_renderer_) {
      message->image = frames_renderer_->render(static_cast<std::size_t>(event.camera), event.index).image;
      if (rotated_[static_cast<std::size_t>(event.camera)]) cv::rotate(message->image, message->image, cv::ROTATE_180);
    }
    if (event.camera == 0) ++frames_;
    out.emit("image", message);
  }

  std::string scenario_path_;
  std::optional<long long> seed_;
  std::optional<double> duration_s_;
  bool render_images_ = true;
  int threads_ = 0;
  std::unique_ptr<SimulatedSite> site_;
  std::unique_ptr<SiteFrames> frames_renderer_;
  std::vector<Event> schedule_;
  std::vector<bool> rotated_;  // per camera: the rig's rotate_180
  std::size_t next_ = 0;
  std::size_t frames_ = 0;
};

}  // namespace

MVP_REGISTER_MODULE(SimulatorSource, "simulator");

}  // namespace mvp::sim
