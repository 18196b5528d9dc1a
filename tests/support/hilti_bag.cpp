#include "tests/support/hilti_bag.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/io/ros2/ros2_bag.hpp"
#include "core/io/ros2/sensor_messages.hpp"

namespace mvp::test {

double testImuValue(int i, int axis) { return 0.001 * i + axis / 7.0 + 1e-13 * (i % 5); }

std::string writeHiltiBag(const std::string& dir, const std::string& name, const HiltiBagOptions& options) {
  const std::string folder = dir + "/" + name;
  Ros2BagWriter bag(folder);
  bag.addTopic("/cam0/image_raw/compressed", kCompressedImageType);
  bag.addTopic("/cam1/image_raw/compressed", kCompressedImageType);
  bag.addTopic("/imu/data_raw", kImuType);
  const std::int64_t t0 = 10000LL * 1000000000LL;
  const std::int64_t frame_ns = 33366667;
  int imu_index = 0;
  for (int f = 0; f < options.frames; ++f) {
    for (int k = 0; k < options.imu_per_frame; ++k, ++imu_index) {
      ImuMessageRos imu;
      const std::int64_t t = t0 - 5000000 + f * frame_ns + k * (frame_ns / options.imu_per_frame);
      imu.header.sec = static_cast<std::int32_t>(t / 1000000000LL);
      imu.header.nanosec = static_cast<std::uint32_t>(t % 1000000000LL);
      imu.angular_velocity = Eigen::Vector3d(testImuValue(imu_index, 0), testImuValue(imu_index, 1), testImuValue(imu_index, 2));
      imu.linear_acceleration = Eigen::Vector3d(testImuValue(imu_index, 3), testImuValue(imu_index, 4), testImuValue(imu_index, 5));
      bag.write("/imu/data_raw", t + 200000, encodeImu(imu));
    }
    for (int c = 0; c < 2; ++c) {
      cv::Mat rgb(options.height, options.width, CV_8UC3, cv::Scalar(40 * c, 100, 30 + 10 * f));
      cv::circle(rgb, {options.width / 2, options.height / 2}, options.height / 4, cv::Scalar(255, 255, 255), -1);
      CompressedImageMessage image;
      const std::int64_t t = t0 + f * frame_ns;
      image.header.sec = static_cast<std::int32_t>(t / 1000000000LL);
      image.header.nanosec = static_cast<std::uint32_t>(t % 1000000000LL);
      image.header.frame_id = "cam" + std::to_string(c);
      image.format = "rgb8; jpeg compressed bgr8";
      cv::imencode(".jpg", rgb, image.data);
      if (c == 0 && f == options.corrupt_frame) image.data.resize(image.data.size() / 8);
      bag.write(c == 0 ? "/cam0/image_raw/compressed" : "/cam1/image_raw/compressed", t + 9000000,
                encodeCompressedImage(image));
    }
  }
  bag.close();
  return folder;
}

}  // namespace mvp::test
