#include "core/io/ros2/bag_to_asl.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/io/hilti_init_poses.hpp"
#include "core/io/ros2/ros2_bag.hpp"
#include "core/io/ros2/sensor_messages.hpp"
#include "core/io/tum.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

// "jpeg", "png", or ROS image_transport's "bgr8; jpeg compressed bgr8".
std::string extensionOf(const std::string& format) {
  if (format.find("png") != std::string::npos) return ".png";
  if (format.find("jpeg") != std::string::npos || format.find("jpg") != std::string::npos) return ".jpg";
  return ".bin";
}

void checkType(const Ros2BagReader& bag, const std::string& topic, const char* type) {
  const BagTopic* info = bag.topic(topic);
  if (info->type != type) {
    throw Error(bag.path(), "", "topic " + topic + " carries " + (info->type.empty() ? "an unknown type" : info->type) +
                                    ", expected " + type);
  }
}

void copyFile(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw Error(from.string(), "", "cannot copy to " + to.string() + ": " + ec.message());
}

void copyCalibration(const std::string& imucam, const fs::path& output) {
  if (!fs::exists(imucam)) throw Error(imucam, "", "calibration file not found");
  const fs::path calib = output / "calib";
  fs::create_directories(calib);
  copyFile(imucam, calib / "kalibr_imucam_chain.yaml");
  const fs::path folder = fs::path(imucam).parent_path();
  for (const char* name : {"kalibr_imu_chain.yaml", "mask_cam0.png", "mask_cam1.png"}) {
    if (fs::exists(folder / name)) copyFile(folder / name, calib / name);
  }
}

}  // namespace

BagConversionSummary convertBagToAsl(const BagConversionOptions& options) {
  Ros2BagReader bag(options.bag);
  std::vector<std::string> topics = options.image_topics;
  topics.push_back(options.imu_topic);
  bag.selectTopics(topics);
  for (const std::string& topic : options.image_topics) checkType(bag, topic, kCompressedImageType);
  checkType(bag, options.imu_topic, kImuType);

  const fs::path output(options.output);
  fs::create_directories(output / "imu0");
  std::vector<std::ofstream> image_csvs;
  for (std::size_t c = 0; c < options.image_topics.size(); ++c) {
    const fs::path camera = output / ("cam" + std::to_string(c));
    fs::create_directories(camera / "data");
    image_csvs.emplace_back(camera / "data.csv");
    image_csvs.back() << "#timestamp [ns],filename\n";
  }
  std::ofstream imu_csv(output / "imu0" / "data.csv");
  imu_csv << "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
             "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n";

  BagConversionSummary summary;
  summary.images_written.assign(options.image_topics.size(), 0);
  std::vector<std::int64_t> last_stamp(topics.size(), INT64_MIN);
  BagMessage message;
  char row[512];
  while (bag.next(&message)) {
    const auto topic_index = static_cast<std::size_t>(std::find(topics.begin(), topics.end(), message.topic) - topics.begin());
    if (topic_index == options.image_topics.size()) {
      const ImuMessageRos imu = decodeImu(message.data, message.context);
      const std::int64_t t = imu.header.stampNs();
      if (t <= last_stamp[topic_index]) {
        ++summary.stamps_skipped;
        spdlog::warn("{}: stamp {} not after the previous one, skipped", message.context, t);
        continue;
      }
      last_stamp[topic_index] = t;
      const Eigen::Vector3d& w = imu.angular_velocity;
      const Eigen::Vector3d& a = imu.linear_acceleration;
      std::snprintf(row, sizeof(row), "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<long long>(t), w.x(),
                    w.y(), w.z(), a.x(), a.y(), a.z());
      imu_csv << row;
      ++summary.imu_written;
      continue;
    }
    const CompressedImageMessage image = decodeCompressedImage(message.data, message.context);
    const std::int64_t t = image.header.stampNs();
    if (t <= last_stamp[topic_index]) {
      ++summary.stamps_skipped;
      spdlog::warn("{}: stamp {} not after the previous one, skipped", message.context, t);
      continue;
    }
    if (options.verify_images && cv::imdecode(image.data, cv::IMREAD_UNCHANGED).empty()) {
      ++summary.images_skipped;
      spdlog::warn("{}: image payload ({}) does not decode, skipped", message.context, image.format);
      continue;
    }
    last_stamp[topic_index] = t;
    const std::string name = std::to_string(t) + extensionOf(image.format);
    const fs::path file = output / ("cam" + std::to_string(topic_index)) / "data" / name;
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(image.data.data()), static_cast<std::streamsize>(image.data.size()));
    if (!out) throw Error(file.string(), "", "write failed (disk full?)");
    image_csvs[topic_index] << t << "," << name << "\n";
    ++summary.images_written[topic_index];
  }
  for (auto& csv : image_csvs) csv.flush();
  imu_csv.flush();
  if (!imu_csv) throw Error((output / "imu0" / "data.csv").string(), "", "write failed (disk full?)");

  if (!options.calibration.empty()) copyCalibration(options.calibration, output);
  if (!options.init_poses_csv.empty()) {
    fs::path bag_path = fs::path(options.bag).lexically_normal();
    if (bag_path.filename().empty()) bag_path = bag_path.parent_path();  // "DIR/"
    const std::string sequence = options.sequence.empty() ? bag_path.filename().string() : options.sequence;
    const HiltiInitPose init = findHiltiInitPose(options.init_poses_csv, sequence);
    writeTum((output / "init_pose.tum").string(), {init.pose});
    if (!options.floorplans_dir.empty()) {
      copyFile(fs::path(options.floorplans_dir) / init.floor_plan, output / "floorplan.png");
    }
  }
  return summary;
}

}  // namespace mvp
