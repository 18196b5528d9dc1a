#pragma once
// Reader and writer of ROS 2's CDR serialization (XCDR1 as rosbag2 stores it): a 4-byte encapsulation
// header, then primitives aligned to their own size relative to the end of that header. Written by hand
// because rosbag2 and its serialization libraries are not packaged for Debian 12, and we need only the
// few primitives of the sensor messages we read.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mvp {

class CdrReader {
 public:
  // `context` names the message in errors (e.g. "bag.db3, /imu/data_raw message 12").
  CdrReader(std::span<const std::uint8_t> data, std::string context);

  std::int32_t int32();
  std::uint32_t uint32();
  double float64();
  std::string string();
  // A sequence<uint8> as a view into the message (valid while the message buffer lives).
  std::span<const std::uint8_t> byteSequence();
  std::size_t remaining() const { return data_.size() - position_; }

 private:
  void align(std::size_t size);
  const std::uint8_t* take(std::size_t size);
  template <typename T>
  T primitive();

  std::span<const std::uint8_t> data_;
  std::string context_;
  std::size_t position_ = 4;
  bool big_endian_ = false;
};

class CdrWriter {
 public:
  CdrWriter();  // little-endian encapsulation, as ROS 2 writes on x86
  void int32(std::int32_t value);
  void uint32(std::uint32_t value);
  void float64(double value);
  void string(const std::string& value);
  void byteSequence(std::span<const std::uint8_t> bytes);
  const std::vector<std::uint8_t>& bytes() const { return buffer_; }

 private:
  void align(std::size_t size);
  template <typename T>
  void primitive(T value);
  std::vector<std::uint8_t> buffer_;
};

}  // namespace mvp
