// Peak memory of `convert` on a large synthetic Hilti-layout bag: the converter must stream (bounded
// memory whatever the bag's size). Writes a bag of the requested size in the build folder, converts it in
// a child process, records the child's peak RSS, and removes both.
//   bag_convert_memory SCRATCH_DIR [SIZE_MIB=1024] [RESULT_JSON]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/io/json_file.hpp"
#include "core/io/ros2/bag_to_asl.hpp"
#include "core/io/ros2/ros2_bag.hpp"
#include "core/io/ros2/sensor_messages.hpp"

namespace fs = std::filesystem;

namespace {

// A 1472x1440 noisy JPEG of about a Hilti frame's size; a few variants are cycled.
std::vector<std::vector<std::uint8_t>> makePayloads() {
  std::vector<std::vector<std::uint8_t>> payloads;
  cv::RNG rng(7);
  for (int i = 0; i < 4; ++i) {
    cv::Mat image(1440, 1472, CV_8UC3);
    rng.fill(image, cv::RNG::UNIFORM, 0, 255);
    std::vector<std::uint8_t> jpeg;
    cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 60});
    payloads.push_back(jpeg);
  }
  return payloads;
}

std::uint64_t writeBag(const std::string& folder, std::uint64_t target_bytes) {
  mvp::Ros2BagWriter bag(folder);
  bag.addTopic("/cam0/image_raw/compressed", mvp::kCompressedImageType);
  bag.addTopic("/cam1/image_raw/compressed", mvp::kCompressedImageType);
  bag.addTopic("/imu/data_raw", mvp::kImuType);
  const auto payloads = makePayloads();
  std::uint64_t written = 0;
  std::int64_t t = 10000LL * 1000000000LL;
  for (int frame = 0; written < target_bytes; ++frame) {
    for (int k = 0; k < 33; ++k) {
      mvp::ImuMessageRos imu;
      const std::int64_t ti = t + k * 1000000LL;
      imu.header.sec = static_cast<std::int32_t>(ti / 1000000000LL);
      imu.header.nanosec = static_cast<std::uint32_t>(ti % 1000000000LL);
      imu.linear_acceleration = Eigen::Vector3d(0, 0, 9.81);
      const auto bytes = mvp::encodeImu(imu);
      bag.write("/imu/data_raw", ti, bytes);
      written += bytes.size();
    }
    for (int c = 0; c < 2; ++c) {
      mvp::CompressedImageMessage image;
      image.header.sec = static_cast<std::int32_t>(t / 1000000000LL);
      image.header.nanosec = static_cast<std::uint32_t>(t % 1000000000LL);
      image.format = "jpeg";
      image.data = payloads[(frame + c) % payloads.size()];
      const auto bytes = mvp::encodeCompressedImage(image);
      bag.write(c == 0 ? "/cam0/image_raw/compressed" : "/cam1/image_raw/compressed", t + 1000, bytes);
      written += bytes.size();
    }
    t += 33366667;
  }
  bag.close();
  return written;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCRATCH_DIR [SIZE_MIB] [RESULT_JSON]\n", argv[0]);
    return 2;
  }
  const fs::path scratch = fs::path(argv[1]) / "bag_convert_memory";
  const std::uint64_t size_mib = argc > 2 ? std::stoull(argv[2]) : 1024;
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const std::uint64_t bytes = writeBag((scratch / "bag").string(), size_mib << 20);
  const double bag_mib = static_cast<double>(fs::file_size(scratch / "bag" / "bag_0.db3")) / (1 << 20);

  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0) {
    mvp::BagConversionOptions options;
    options.bag = (scratch / "bag").string();
    options.output = (scratch / "dataset").string();
    try {
      mvp::convertBagToAsl(options);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "convert failed: %s\n", e.what());
      _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  const double peak_rss_mib = usage.ru_maxrss / 1024.0;
  fs::remove_all(scratch);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return 1;

  const nlohmann::json result = {{"bag_size_mib", bag_mib},
                                 {"payload_bytes", bytes},
                                 {"convert_seconds", seconds},
                                 {"convert_peak_rss_mib", peak_rss_mib}};
  std::printf("%s\n", result.dump(2).c_str());
  if (argc > 3) mvp::writeJsonFile(argv[3], result);
  return 0;
}
