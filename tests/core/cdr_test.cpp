#include "core/io/ros2/cdr.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace mvp {
namespace {

TEST(Cdr, RoundTripsWithAlignment) {
  CdrWriter out;
  out.string("abc");  // 4 + 4 bytes: the next double needs 4 bytes of padding (offset 8 -> 8 is aligned)
  out.int32(-7);
  out.float64(3.25);
  const std::vector<std::uint8_t> payload = {1, 2, 3};
  out.byteSequence(payload);
  out.uint32(42);
  const auto& bytes = out.bytes();
  ASSERT_EQ(bytes[0], 0);
  ASSERT_EQ(bytes[1], 1);  // little-endian encapsulation
  CdrReader in(bytes, "test");
  EXPECT_EQ(in.string(), "abc");
  EXPECT_EQ(in.int32(), -7);
  EXPECT_EQ(in.float64(), 3.25);
  const auto sequence = in.byteSequence();
  EXPECT_EQ(std::vector<std::uint8_t>(sequence.begin(), sequence.end()), payload);
  EXPECT_EQ(in.uint32(), 42u);
  EXPECT_EQ(in.remaining(), 0u);
}

TEST(Cdr, DoubleIsAlignedToEightBytesAfterTheHeader) {
  CdrWriter out;
  out.int32(1);
  out.float64(2.0);
  EXPECT_EQ(out.bytes().size(), 4u + 4u + 4u + 8u);  // header, int32, padding, double
}

TEST(Cdr, ReadsBigEndianEncapsulation) {
  const std::vector<std::uint8_t> bytes = {0, 0, 0, 0, 0, 0, 1, 2};
  CdrReader in(bytes, "be");
  EXPECT_EQ(in.uint32(), 258u);
}

TEST(Cdr, TruncationAndBadHeadersAreErrorsNamingTheMessage) {
  CdrWriter out;
  out.string("a long enough string");
  std::vector<std::uint8_t> bytes = out.bytes();
  bytes.resize(bytes.size() - 5);
  CdrReader in(bytes, "bag.db3, /topic message 3");
  try {
    in.string();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bag.db3, /topic message 3"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  }
  EXPECT_THROW(CdrReader(std::vector<std::uint8_t>{0, 1}, "short"), Error);
  EXPECT_THROW(CdrReader(std::vector<std::uint8_t>{0, 7, 0, 0}, "xcdr2"), Error);
  // A sequence length beyond the buffer must not read out of bounds.
  const std::vector<std::uint8_t> huge = {0, 1, 0, 0, 0xff, 0xff, 0xff, 0x7f, 1, 2};
  CdrReader reader(huge, "huge");
  EXPECT_THROW(reader.byteSequence(), Error);
}

}  // namespace
}  // namespace mvp
