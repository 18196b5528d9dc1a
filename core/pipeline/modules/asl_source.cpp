// Pipeline source `asl_source`: replays an ASL/EuRoC dataset folder (the contract's layout, also what
// `simulate` and `convert` write) as "imu" and "image" messages in IMU-clock order, so every image arrives
// after the IMU samples up to its (shifted) time.
#include <algorithm>
#include <spdlog/spdlog.h>

#include "core/io/asl_dataset.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"

namespace mvp {
namespace {

class AslSource : public SourceModule {
 public:
  void configure(const ConfigNode& params) override {
    cameras_ = params.get<std::vector<int>>("cameras", {});
    decode_images_ = params.get<bool>("decode_images", true);
    start_offset_s_ = params.getInRange<double>("start_offset_s", 0.0, 0.0, 1e9);
    duration_s_ = params.getInRange<double>("duration_s", 0.0, 0.0, 1e9);
    for (int camera : cameras_) {
      if (camera < 0) params.fail("cameras", "camera indices are >= 0");
    }
  }

  std::vector<PortSpec> outputs() const override {
    return {port<ImuMessage>("imu"), port<ImageMessage>("image")};
  }

  void start(const RunContext& context) override {
    dataset_ = std::make_unique<AslDataset>(AslDataset::open(context.dataset_dir));
    if (cameras_.empty()) {
      for (std::size_t c = 0; c < dataset_->cameraCount(); ++c) cameras_.push_back(static_cast<int>(c));
    }
    for (int camera : cameras_) {
      if (static_cast<std::size_t>(camera) >= dataset_->cameraCount()) {
        throw Error(context.dataset_dir, "", "asl_source: camera " + std::to_string(camera) + " requested, the dataset has " +
                                                 std::to_string(dataset_->cameraCount()));
      }
    }
    buildSchedule(context.rig);
    for (int camera : cameras_) {
      const bool rotate = context.rig && static_cast<std::size_t>(camera) < context.rig->cameras.size() &&
                          context.rig->cameras[camera].rotate_180;
      if (rotate) rotated_cameras_.push_back(camera);
    }
  }

  bool produce(Emitter& out) override {
    if (next_ >= schedule_.size()) return false;
    const Event& event = schedule_[next_++];
    if (event.camera < 0) {
      auto message = std::make_shared<ImuMessage>();
      message->sample = dataset_->imu()[event.index];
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
  double sequenceDuration() const override { return last_frame_s_ - first_frame_s_; }
  std::size_t framesProduced() const override { return frames_; }

  nlohmann::json report() const override {
    nlohmann::json report = {{"frames", frames_}, {"skipped_images", skipped_}, {"imu_samples", imu_samples_}};
    // A window cut out of the data (start_offset_s, duration_s): the evaluation scores only the
    // reference inside it, as the rest was never given to the run.
    if (clipped_) report["clip_s"] = {first_frame_s_, last_frame_s_};
    return report;
  }

 private:
  struct Event {
    double t_imu;    // time on the IMU clock
    int camera;      // -1 for an IMU sample
    std::size_t index;
  };

  void buildSchedule(const Rig* rig) {
    const auto& cam0 = dataset_->images(static_cast<std::size_t>(cameras_.front()));
    if (cam0.empty()) throw Error(dataset_->root(), "", "asl_source: the dataset has no images");
    const double t_begin = cam0.front().t_ns * 1e-9 + start_offset_s_;
    const double t_end = duration_s_ > 0.0 ? t_begin + duration_s_ : 1e300;
    first_frame_s_ = 1e300;
    last_frame_s_ = -1e300;
    for (int camera : cameras_) {
      const double shift = (rig && static_cast<std::size_t>(camera) < rig->cameras.size())
                               ? rig->cameras[camera].time_shift_s
                               : 0.0;
      const auto& images = dataset_->images(static_cast<std::size_t>(camera));
      for (std::size_t i = 0; i < images.size(); ++i) {
        const double t = images[i].t_ns * 1e-9;
        if (t < t_begin || t > t_end) {
          clipped_ = clipped_ || camera == cameras_.front();
          continue;
        }
        schedule_.push_back({t + shift, camera, i});
        if (camera == cameras_.front()) {
          first_frame_s_ = std::min(first_frame_s_, t);
          last_frame_s_ = std::max(last_frame_s_, t);
        }
      }
    }
    // IMU samples from the start of the data (a filter may want the samples before the first image),
    // up to the end of the selected window.
    const auto& imu = dataset_->imu();
    for (std::size_t i = 0; i < imu.size(); ++i) {
      if (imu[i].t > t_end + 0.1) break;
      schedule_.push_back({imu[i].t, -1, i});
    }
    // IMU first on equal times, then by camera index: a fixed order for deterministic runs.
    std::stable_sort(schedule_.begin(), schedule_.end(), [](const Event& a, const Event& b) {
      if (a.t_imu != b.t_imu) return a.t_imu < b.t_imu;
      return a.camera < b.camera;
    });
    imu_samples_ = 0;
    for (const Event& e : schedule_) imu_samples_ += e.camera < 0 ? 1 : 0;
    if (first_frame_s_ > last_frame_s_) first_frame_s_ = last_frame_s_ = t_begin;
  }

  void emitImage(const Event& event, Emitter& out) {
    const ImageRecord& record = dataset_->images(static_cast<std::size_t>(event.camera))[event.index];
    auto message = std::make_shared<ImageMessage>();
    message->camera = event.camera;
    message->t_ns = record.t_ns;
    message->t = record.t_ns * 1e-9;
    message->index = event.index;
    if (decode_images_) {
      try {
        message->image = dataset_->loadImage(static_cast<std::size_t>(event.camera), event.index);
        if (std::find(rotated_cameras_.begin(), rotated_cameras_.end(), event.camera) != rotated_cameras_.end()) {
          cv::rotate(message->image, message->image, cv::ROTATE_180);
        }
      } catch (const Error& e) {
        // One corrupt frame should not end a long run: it is logged and skipped (docs/datasets.md).
        spdlog::warn("skipping image: {}", e.what());
        ++skipped_;
        return;
      }
    }
    if (event.camera == cameras_.front()) ++frames_;
    out.emit("image", message);
  }

  std::vector<int> cameras_;
  std::vector<int> rotated_cameras_;  // the rig's rotate_180 cameras
  bool decode_images_ = true;
  double start_offset_s_ = 0.0;
  double duration_s_ = 0.0;
  std::unique_ptr<AslDataset> dataset_;
  std::vector<Event> schedule_;
  std::size_t next_ = 0;
  std::size_t frames_ = 0;
  std::size_t skipped_ = 0;
  std::size_t imu_samples_ = 0;
  double first_frame_s_ = 0.0;
  double last_frame_s_ = 0.0;
  bool clipped_ = false;  // frames of the first camera lie outside the window
};

}  // namespace

MVP_REGISTER_MODULE(AslSource, "asl_source");

}  // namespace mvp
