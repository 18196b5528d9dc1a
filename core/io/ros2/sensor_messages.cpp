#include "core/io/ros2/sensor_messages.hpp"

#include "core/error.hpp"
#include "core/io/ros2/cdr.hpp"

namespace mvp {
namespace {

RosHeader readHeader(CdrReader& in) {
  RosHeader header;
  header.sec = in.int32();
  header.nanosec = in.uint32();
  header.frame_id = in.string();
  return header;
}

void writeHeader(CdrWriter& out, const RosHeader& header) {
  out.int32(header.sec);
  out.uint32(header.nanosec);
  out.string(header.frame_id);
}

template <int N>
Eigen::Matrix<double, N, 1> readVector(CdrReader& in) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = in.float64();
  return v;
}

std::array<double, 9> readCovariance(CdrReader& in) {
  std::array<double, 9> values{};
  for (double& value : values) value = in.float64();
  return values;
}

template <typename Vector>
void writeValues(CdrWriter& out, const Vector& values) {
  for (double value : values) out.float64(value);
}

// CDR pads a message to a multiple of 4 bytes at most; more left over means a different layout.
void expectEnd(const CdrReader& in, const std::string& context, const char* type) {
  if (in.remaining() >= 4) {
    throw Error(context, "", std::string("message is not a ") + type + " (" + std::to_string(in.remaining()) +
                                 " bytes left after decoding)");
  }
}

}  // namespace

CompressedImageMessage decodeCompressedImage(std::span<const std::uint8_t> cdr, const std::string& context) {
  CdrReader in(cdr, context);
  CompressedImageMessage message;
  message.header = readHeader(in);
  message.format = in.string();
  const auto data = in.byteSequence();
  message.data.assign(data.begin(), data.end());
  expectEnd(in, context, kCompressedImageType);
  return message;
}

ImuMessageRos decodeImu(std::span<const std::uint8_t> cdr, const std::string& context) {
  CdrReader in(cdr, context);
  ImuMessageRos message;
  message.header = readHeader(in);
  message.orientation_xyzw = readVector<4>(in);
  message.orientation_covariance = readCovariance(in);
  message.angular_velocity = readVector<3>(in);
  message.angular_velocity_covariance = readCovariance(in);
  message.linear_acceleration = readVector<3>(in);
  message.linear_acceleration_covariance = readCovariance(in);
  expectEnd(in, context, kImuType);
  return message;
}

std::vector<std::uint8_t> encodeCompressedImage(const CompressedImageMessage& message) {
  CdrWriter out;
  writeHeader(out, message.header);
  out.string(message.format);
  out.byteSequence(message.data);
  return out.bytes();
}

std::vector<std::uint8_t> encodeImu(const ImuMessageRos& message) {
  CdrWriter out;
  writeHeader(out, message.header);
  writeValues(out, message.orientation_xyzw);
  writeValues(out, message.orientation_covariance);
  writeValues(out, message.angular_velocity);
  writeValues(out, message.angular_velocity_covariance);
  writeValues(out, message.linear_acceleration);
  writeValues(out, message.linear_acceleration_covariance);
  return out.bytes();
}

}  // namespace mvp
