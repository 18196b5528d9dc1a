#include "core/io/tum.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = test::scratchDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Runs readTum on `text` and returns the error's location, failing the test when nothing is thrown.
std::string errorLocationOf(const std::string& text) {
  const std::string path = writeText("bad.tum", text);
  try {
    readTum(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    return e.location();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

TEST(TumIo, ReadsHiltiGroundTruth) {
  MVP_SHARED_DATA_OR_SKIP(path, "hilti2026/groundtruth/floor_1_2025-05-05_run_1.txt");
  const std::vector<StampedPose> poses = readTum(path);
  ASSERT_EQ(poses.size(), 3923u);
  EXPECT_DOUBLE_EQ(poses.front().t, 10003.203206);
  EXPECT_NEAR(poses.front().pose.translation().x(), 36.590369213407, 1e-12);
  EXPECT_NEAR(poses.front().pose.quaternion().w(), 0.8208459653336264, 1e-9);
  EXPECT_NEAR(poses.back().t - poses.front().t, 131.0, 1.0);
}

TEST(TumIo, SkipsCommentsAndBlankLinesAndAcceptsTabsAndCrlf) {
  const std::string path =
      writeText("ok.tum", "# header\n\n  # indented comment\n1.0 1 2 3 0 0 0 1\r\n2.5\t4 5 6 0 0 1 0\n   \n");
  const std::vector<StampedPose> poses = readTum(path);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[1].t, 2.5);
  EXPECT_EQ(poses[1].pose.translation(), Eigen::Vector3d(4, 5, 6));
  EXPECT_NEAR(poses[1].pose.quaternion().z(), 1.0, 1e-15);
}

TEST(TumIo, NormalizesQuaternionsWithinRoundingTolerance) {
  const std::vector<StampedPose> poses = readTum(writeText("ok.tum", "0 0 0 0 0 0 0 1.0004\n"));
  EXPECT_NEAR(poses[0].pose.quaternion().norm(), 1.0, 1e-15);
}

TEST(TumIo, RejectsMalformedLinesNamingTheLine) {
  EXPECT_EQ(errorLocationOf("# h\n0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n"), "line 3");    // 7 fields
  EXPECT_EQ(errorLocationOf("0 0 0 0 0 0 0 1 9\n"), "line 1");                     // 9 fields
  EXPECT_EQ(errorLocationOf("0 0 0 x 0 0 0 1\n"), "line 1");                       // not a number
  EXPECT_EQ(errorLocationOf("0 0 0 1.5e 0 0 0 1\n"), "line 1");                    // trailing junk
  EXPECT_EQ(errorLocationOf("0 0 0 nan 0 0 0 1\n"), "line 1");                     // not finite
  EXPECT_EQ(errorLocationOf("0 0 0 0 0 0 0 1.1\n"), "line 1");                     // not unit
  EXPECT_EQ(errorLocationOf("1 0 0 0 0 0 0 1\n\n1 0 0 0 0 0 0 1\n"), "line 3");    // repeated time
  EXPECT_EQ(errorLocationOf("2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"), "line 2");      // time going back
}

TEST(TumIo, MissingFileThrows) {
  EXPECT_THROW(readTum(test::scratchDir() + "/absent.tum"), Error);
}

TEST(TumIo, RoundTripKeepsFullPrecision) {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 50; ++i) {
    Vector6d xi;
    xi << 0.1 * i, -0.3, 2.0 + 0.01 * i, 1.0 / 3.0 + i, -7.123456789012345, 1e-9 * i;
    poses.push_back({10000.0 + 0.0334 * i + 1e-9, SE3::exp(xi)});
  }
  const std::string path = test::scratchDir() + "/trajectory.tum";
  writeTum(path, poses);
  const std::vector<StampedPose> back = readTum(path);
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(back[i].t, poses[i].t, 1e-9);
    EXPECT_EQ(back[i].pose.translation(), poses[i].pose.translation());
    EXPECT_TRUE(back[i].pose.quaternion().coeffs().isApprox(poses[i].pose.quaternion().coeffs(), 1e-15));
  }
  std::ifstream in(path);
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line, "# timestamp tx ty tz qx qy qz qw");
}

TEST(TumIo, EmptyHeaderWritesNoCommentLine) {
  const std::string path = test::scratchDir() + "/trajectory.tum";
  writeTum(path, {{1.0, SE3()}}, "");
  std::ifstream in(path);
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line, "1.000000000 0 0 0 0 0 0 1");
}

TEST(TumIo, FailedWriteLeavesTheExistingFileWholeAndNoTemporary) {
  const std::string dir = test::scratchDir();
  const std::string path = dir + "/trajectory.tum";
  writeTum(path, {{1.0, SE3()}, {2.0, SE3()}});
  EXPECT_THROW(writeTum(path, {{3.0, SE3()}, {3.0, SE3()}}), Error);  // not increasing
  EXPECT_EQ(readTum(path).size(), 2u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  EXPECT_THROW(writeTum(dir + "/no/such/folder/t.tum", {{1.0, SE3()}}), Error);
}

}  // namespace
}  // namespace mvp
