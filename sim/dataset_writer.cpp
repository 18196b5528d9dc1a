#include "sim/dataset_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "core/io/json_file.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

// Fast PNG: the images are noisy, so stronger compression costs time and gains little.
const std::vector<int> kPngParams{cv::IMWRITE_PNG_COMPRESSION, 1};

std::string cameraDir(const std::string& dir, std::size_t cam) {
  return (fs::path(dir) / ("cam" + std::to_string(cam))).string();
}

}  // namespace

std::int64_t toNanoseconds(double t) { return std::llround(t * 1e9); }

DatasetWriter::DatasetWriter(std::string dir, std::size_t camera_count, bool overwrite)
    : dir_(std::move(dir)), camera_count_(camera_count) {
  std::error_code ec;
  if (fs::exists(fs::path(dir_) / "cam0" / "data.csv", ec) && !overwrite) {
    throw Error(dir_, "", "already holds a dataset");
  }
  for (std::size_t cam = 0; cam < camera_count_; ++cam) {
    // Stale frames of an earlier, longer simulation would otherwise stay beside the new ones.
    fs::remove_all(fs::path(cameraDir(dir_, cam)), ec);
    fs::create_directories(fs::path(cameraDir(dir_, cam)) / "data");
    fs::create_directories(fs::path(cameraDir(dir_, cam)) / "labels");
  }
  fs::create_directories(fs::path(dir_) / "imu0");
}

void DatasetWriter::writeImu(const std::vector<ImuSample>& samples) const {
  std::string text = "#timestamp [ns],w_x [rad s^-1],w_y [rad s^-1],w_z [rad s^-1],a_x [m s^-2],a_y [m s^-2],a_z [m s^-2]\n";
  text.reserve(samples.size() * 140);
  char line[256];
  for (const ImuSample& s : samples) {
    std::snprintf(line, sizeof line, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  static_cast<long long>(toNanoseconds(s.t)), s.gyro.x(), s.gyro.y(), s.gyro.z(), s.accel.x(),
                  s.accel.y(), s.accel.z());
    text += line;
  }
  writeTextFileAtomically((fs::path(dir_) / "imu0" / "data.csv").string(), text);
}

void DatasetWriter::writeFrame(std::size_t cam, std::int64_t t_ns, const cv::Mat& image, const cv::Mat& labels) const {
  const std::string name = std::to_string(t_ns) + ".png";
  const std::string image_path = (fs::path(cameraDir(dir_, cam)) / "data" / name).string();
  if (!cv::imwrite(image_path, image, kPngParams)) throw Error(image_path, "", "cannot write image");
  if (!labels.empty()) {
    const std::string label_path = (fs::path(cameraDir(dir_, cam)) / "labels" / name).string();
    if (!cv::imwrite(label_path, labels, kPngParams)) throw Error(label_path, "", "cannot write labels");
  }
}

void DatasetWriter::finish(const std::vector<std::int64_t>& frame_stamps_ns) const {
  for (std::size_t cam = 0; cam < camera_count_; ++cam) {
    std::string text = "#timestamp [ns],filename\n";
    for (const std::int64_t t : frame_stamps_ns) text += std::to_string(t) + "," + std::to_string(t) + ".png\n";
    writeTextFileAtomically((fs::path(cameraDir(dir_, cam)) / "data.csv").string(), text);
  }
}

}  // namespace mvp::sim
