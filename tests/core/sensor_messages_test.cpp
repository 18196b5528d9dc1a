#include "core/io/ros2/sensor_messages.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace mvp {
namespace {

ImuMessageRos sampleImu() {
  ImuMessageRos imu;
  imu.header.sec = 10003;
  imu.header.nanosec = 123456789;
  imu.header.frame_id = "imu";
  imu.orientation_xyzw = Eigen::Vector4d(0, 0, 0, 1);
  imu.orientation_covariance[0] = -1.0;
  imu.angular_velocity = Eigen::Vector3d(0.1, -0.2, 1.0 / 3.0);
  imu.linear_acceleration = Eigen::Vector3d(0.01, 9.80665, -0.5);
  imu.linear_acceleration_covariance[8] = 1e-4;
  return imu;
}

TEST(SensorMessages, ImuRoundTripsBitExact) {
  const ImuMessageRos imu = sampleImu();
  const std::vector<std::uint8_t> bytes = encodeImu(imu);
  const ImuMessageRos back = decodeImu(bytes, "imu");
  EXPECT_EQ(back.header.stampNs(), 10003123456789LL);
  EXPECT_EQ(back.header.frame_id, "imu");
  EXPECT_EQ(back.angular_velocity, imu.angular_velocity);  // exact, not near
  EXPECT_EQ(back.linear_acceleration, imu.linear_acceleration);
  EXPECT_EQ(back.orientation_covariance, imu.orientation_covariance);
  EXPECT_EQ(back.linear_acceleration_covariance, imu.linear_acceleration_covariance);
  EXPECT_EQ(encodeImu(back), bytes);
}

TEST(SensorMessages, CompressedImageRoundTripsBitExact) {
  CompressedImageMessage image;
  image.header.sec = 10000;
  image.header.nanosec = 33400000;
  image.header.frame_id = "cam0";
  image.format = "jpeg";
  image.data = {0xff, 0xd8, 0xff, 0xe0, 1, 2, 3};
  const std::vector<std::uint8_t> bytes = encodeCompressedImage(image);
  const CompressedImageMessage back = decodeCompressedImage(bytes, "image");
  EXPECT_EQ(back.header.stampNs(), 10000033400000LL);
  EXPECT_EQ(back.format, "jpeg");
  EXPECT_EQ(back.data, image.data);
}

TEST(SensorMessages, WrongTypeIsDetected) {
  const std::vector<std::uint8_t> imu = encodeImu(sampleImu());
  EXPECT_THROW(decodeCompressedImage(imu, "imu as image"), Error);
  CompressedImageMessage image;
  image.format = "jpeg";
  image.data.assign(400, 7);
  EXPECT_THROW(decodeImu(encodeCompressedImage(image), "image as imu"), Error);
}

}  // namespace
}  // namespace mvp
