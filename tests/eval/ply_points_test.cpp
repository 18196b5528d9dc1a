#include "eval/ply_points.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::eval {
namespace {

TEST(PlyPoints, ReadsAscii) {
  const std::string path = mvp::test::scratchDir() + "/map.ply";
  std::ofstream(path) << "ply\nformat ascii 1.0\ncomment map points\nelement vertex 2\nproperty float x\n"
                         "property float y\nproperty float z\nproperty uchar label\nelement face 0\n"
                         "property list uchar int vertex_indices\nend_header\n1 2 3 7\n-4.5 5 6.25 1\n";
  const auto points = readPlyPoints(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1], Eigen::Vector3d(-4.5, 5, 6.25));
}

TEST(PlyPoints, ReadsBinaryLittleEndianWithOtherProperties) {
  const std::string path = mvp::test::scratchDir() + "/map.ply";
  {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty uchar label\nproperty double x\n"
           "property double y\nproperty double z\nproperty float confidence\nend_header\n";
    for (int i = 0; i < 2; ++i) {
      const unsigned char label = 3;
      const double xyz[3] = {1.5 + i, -2.0, 0.25 * i};
      const float confidence = 0.5f;
      out.write(reinterpret_cast<const char*>(&label), 1);  // x86 and ARM are little-endian
      out.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));
      out.write(reinterpret_cast<const char*>(&confidence), sizeof(confidence));
    }
  }
  const auto points = readPlyPoints(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1], Eigen::Vector3d(2.5, -2.0, 0.25));
}

TEST(PlyPoints, ErrorsNameTheFile) {
  const std::string dir = mvp::test::scratchDir();
  const auto expect_error = [&](const std::string& text) {
    const std::string path = dir + "/bad.ply";
    std::ofstream(path, std::ios::binary) << text;
    try {
      readPlyPoints(path);
      FAIL() << "no error for: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.source(), path) << e.what();
    }
  };
  expect_error("not a ply\n");
  expect_error("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nend_header\n1 2\n3 4\n");
  expect_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
               "end_header\n1 2 3\n");
  expect_error("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
               "property float z\nend_header\nabc");
  expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  EXPECT_THROW(readPlyPoints(dir + "/missing.ply"), Error);
}

}  // namespace
}  // namespace mvp::eval
