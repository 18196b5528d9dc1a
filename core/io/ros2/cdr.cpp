#include "core/io/ros2/cdr.hpp"

#include <bit>
#include <cstring>

#include "core/error.hpp"

namespace mvp {
namespace {

constexpr std::size_t kHeaderSize = 4;

template <typename T>
T byteSwapped(T value) {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

}  // namespace

CdrReader::CdrReader(std::span<const std::uint8_t> data, std::string context)
    : data_(data), context_(std::move(context)) {
  static_assert(std::endian::native == std::endian::little, "the decoder assumes a little-endian host");
  if (data_.size() < kHeaderSize) throw Error(context_, "", "message shorter than the CDR header");
  // Encapsulation kind: 0x0000 CDR big-endian, 0x0001 CDR little-endian (XCDR1 plain encodings).
  if (data_[0] != 0 || data_[1] > 1) {
    throw Error(context_, "", "unsupported CDR encapsulation " + std::to_string(data_[0]) + "," + std::to_string(data_[1]));
  }
  big_endian_ = data_[1] == 0;
}

void CdrReader::align(std::size_t size) {
  const std::size_t offset = position_ - kHeaderSize;
  const std::size_t padding = (size - offset % size) % size;
  take(padding);
}

const std::uint8_t* CdrReader::take(std::size_t size) {
  if (size > data_.size() - position_) {
    throw Error(context_, "byte " + std::to_string(position_), "truncated message (needs " + std::to_string(size) +
                                                                   " more bytes, has " + std::to_string(remaining()) + ")");
  }
  const std::uint8_t* start = data_.data() + position_;
  position_ += size;
  return start;
}

template <typename T>
T CdrReader::primitive() {
  align(sizeof(T));
  T value;
  std::memcpy(&value, take(sizeof(T)), sizeof(T));
  return big_endian_ ? byteSwapped(value) : value;
}

std::int32_t CdrReader::int32() { return primitive<std::int32_t>(); }
std::uint32_t CdrReader::uint32() { return primitive<std::uint32_t>(); }
double CdrReader::float64() { return primitive<double>(); }

std::string CdrReader::string() {
  const std::uint32_t length = uint32();  // includes the terminating NUL
  if (length == 0) return {};
  const auto* chars = reinterpret_cast<const char*>(take(length));
  if (chars[length - 1] != '\0') throw Error(context_, "byte " + std::to_string(position_), "string without terminator");
  return std::string(chars, length - 1);
}

std::span<const std::uint8_t> CdrReader::byteSequence() {
  const std::uint32_t count = uint32();
  return {take(count), count};
}

CdrWriter::CdrWriter() : buffer_{0x00, 0x01, 0x00, 0x00} {}

void CdrWriter::align(std::size_t size) {
  const std::size_t offset = buffer_.size() - kHeaderSize;
  buffer_.resize(buffer_.size() + (size - offset % size) % size, 0);
}

template <typename T>
void CdrWriter::primitive(T value) {
  align(sizeof(T));
  const std::size_t at = buffer_.size();
  buffer_.resize(at + sizeof(T));
  std::memcpy(buffer_.data() + at, &value, sizeof(T));
}

void CdrWriter::int32(std::int32_t value) { primitive(value); }
void CdrWriter::uint32(std::uint32_t value) { primitive(value); }
void CdrWriter::float64(double value) { primitive(value); }

void CdrWriter::string(const std::string& value) {
  uint32(static_cast<std::uint32_t>(value.size() + 1));
  buffer_.insert(buffer_.end(), value.begin(), value.end());
  buffer_.push_back(0);
}

void CdrWriter::byteSequence(std::span<const std::uint8_t> bytes) {
  uint32(static_cast<std::uint32_t>(bytes.size()));
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

}  // namespace mvp
