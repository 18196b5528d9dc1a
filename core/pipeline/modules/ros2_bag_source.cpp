// Pipeline source `ros2_bag`: streams a ROS 2 bag (the folder given as --dataset) as "imu" and "image"
// messages in the bag's recording order, decoding CompressedImage payloads to grayscale. The bag has no
// calibration: the configuration's rig.calibration must name one.
#include <opencv2/imgcodecs.hpp>
#include <map>
#include <spdlog/spdlog.h>

#include "core/io/ros2/ros2_bag.hpp"
#include "core/io/ros2/sensor_messages.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"

namespace mvp {
namespace {

class Ros2BagSource : public SourceModule {
 public:
  void configure(const ConfigNode& params) override {
    image_topics_ = params.get<std::vector<std::string>>(
        "image_topics", {"/cam0/image_raw/compressed", "/cam1/image_raw/compressed"});
    imu_topic_ = params.get<std::string>("imu_topic", "/imu/data_raw");
    decode_images_ = params.get<bool>("decode_images", true);
    if (image_topics_.empty()) params.fail("image_topics", "at least one image topic is needed");
  }

  std::vector<PortSpec> outputs() const override {
    return {port<ImuMessage>("imu"), port<ImageMessage>("image")};
  }

  void start(const RunContext& context) override {
    bag_ = std::make_unique<Ros2BagReader>(context.dataset_dir);
    std::vector<std::string> topics = image_topics_;
    topics.push_back(imu_topic_);
    bag_->selectTopics(topics);
    for (const std::string& topic : image_topics_) expectType(topic, kCompressedImageType);
    expectType(imu_topic_, kImuType);
    const BagTopic* cam0 = bag_->topic(image_topics_.front());
    total_frames_ = cam0->message_count;
    rotate_.clear();
    for (std::size_t c = 0; c < image_topics_.size(); ++c) {
      rotate_.push_back(context.rig && c < context.rig->cameras.size() && context.rig->cameras[c].rotate_180);
    }
  }

  bool produce(Emitter& out) override {
    BagMessage message;
    if (!bag_->next(&message)) return false;
    if (message.topic == imu_topic_) {
      const ImuMessageRos imu = decodeImu(message.data, message.context);
      auto sample = std::make_shared<ImuMessage>();
      sample->sample.t = imu.header.stampNs() * 1e-9;
      sample->sample.gyro = imu.angular_velocity;
      sample->sample.accel = imu.linear_acceleration;
      sample->t = sample->sample.t;
      out.emit("imu", sample);
      return true;
    }
    const int camera = static_cast<int>(std::find(image_topics_.begin(), image_topics_.end(), message.topic) -
                                        image_topics_.begin());
    const CompressedImageMessage compressed = decodeCompressedImage(message.data, message.context);
    auto image = std::make_shared<ImageMessage>();
    image->camera = camera;
    image->t_ns = compressed.header.stampNs();
    image->t = image->t_ns * 1e-9;
    image->index = counts_[camera]++;
    if (decode_images_) {
      image->image = cv::imdecode(compressed.data, cv::IMREAD_GRAYSCALE);
      if (image->image.empty()) {
        spdlog::warn("skipping image: {}: payload ({}) does not decode", message.context, compressed.format);
        ++skipped_;
        return true;
      }
      if (rotate_[camera]) cv::rotate(image->image, image->image, cv::ROTATE_180);
    }
    if (camera == 0) {
      ++frames_;
      first_frame_s_ = frames_ == 1 ? image->t : first_frame_s_;
      last_frame_s_ = image->t;
    }
    out.emit("image", image);
    return true;
  }

  double progress() const override {
    return total_frames_ ? std::min(1.0, static_cast<double>(frames_) / static_cast<double>(total_frames_)) : 0.0;
  }
  double sequenceDuration() const override { return last_frame_s_ - first_frame_s_; }
  std::size_t framesProduced() const override { return frames_; }
  nlohmann::json report() const override { return {{"frames", frames_}, {"skipped_images", skipped_}}; }

 private:
  void expectType(const std::string& topic, const char* type) const {
    if (bag_->topic(topic)->type != type) {
      throw Error(bag_->path(), "", "topic " + topic + " carries " + bag_->topic(topic)->type + ", expected " + type);
    }
  }

  std::vector<std::string> image_topics_;
  std::string imu_topic_;
  bool decode_images_ = true;
  std::unique_ptr<Ros2BagReader> bag_;
  std::vector<bool> rotate_;
  std::map<int, std::size_t> counts_;
  std::uint64_t total_frames_ = 0;
  std::size_t frames_ = 0;
  std::size_t skipped_ = 0;
  double first_frame_s_ = 0.0;
  double last_frame_s_ = 0.0;
};

}  // namespace

MVP_REGISTER_MODULE(Ros2BagSource, "ros2_bag");

}  // namespace mvp
