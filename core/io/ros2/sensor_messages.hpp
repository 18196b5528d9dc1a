#pragma once
// The ROS 2 message types the Hilti bags carry, decoded from / encoded to CDR:
// sensor_msgs/msg/CompressedImage and sensor_msgs/msg/Imu (with std_msgs/Header).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mvp {

inline constexpr const char* kCompressedImageType = "sensor_msgs/msg/CompressedImage";
inline constexpr const char* kImuType = "sensor_msgs/msg/Imu";

struct RosHeader {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::string frame_id;
  std::int64_t stampNs() const { return static_cast<std::int64_t>(sec) * 1000000000LL + nanosec; }
};

struct CompressedImageMessage {
  RosHeader header;
  std::string format;  // "jpeg", "png", "rgb8; jpeg compressed bgr8", ...
  std::vector<std::uint8_t> data;
};

struct ImuMessageRos {
  RosHeader header;
  Eigen::Vector4d orientation_xyzw = Eigen::Vector4d::Zero();
  std::array<double, 9> orientation_covariance{};
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  std::array<double, 9> angular_velocity_covariance{};
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();
  std::array<double, 9> linear_acceleration_covariance{};
};

// `context` names the message in errors. Trailing bytes after the message are an error too: they mean
// the topic carries another type than declared.
CompressedImageMessage decodeCompressedImage(std::span<const std::uint8_t> cdr, const std::string& context);
ImuMessageRos decodeImu(std::span<const std::uint8_t> cdr, const std::string& context);

std::vector<std::uint8_t> encodeCompressedImage(const CompressedImageMessage& message);
std::vector<std::uint8_t> encodeImu(const ImuMessageRos& message);

}  // namespace mvp
