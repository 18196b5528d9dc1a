#include "eval/wall_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "tests/eval/wall_test_support.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::eval {
namespace {

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = mvp::test::scratchDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(WallFile, RoundTripsTheContractSchema) {
  const std::string path = mvp::test::scratchDir() + "/walls.json";
  const WallFace plan = test::face({0, 0}, {4, 0}, {0, 1}, "exterior");
  test::writeWalls(path, {test::detectedWall(test::face({0, 0.1}, {4, 0.1}, {0, 1}), plan),
                          test::detectedWall(test::face({5, 5}, {5, 9}, {1, 0}), std::nullopt, "tentative")},
                   false);
  const std::vector<Wall> walls = readWallFile(path, WallFileKind::kDetected);
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0].id, "0");
  EXPECT_EQ(walls[0].state, "confirmed");
  EXPECT_DOUBLE_EQ(walls[0].face.p1.x(), 4.0);
  ASSERT_TRUE(walls[0].plan_face.has_value());
  EXPECT_EQ(walls[0].plan_face->face_class, "exterior");
  EXPECT_EQ(walls[1].state, "tentative");
  EXPECT_FALSE(walls[1].plan_face.has_value());
  EXPECT_FALSE(walls[0].reference_stamp_s.has_value());
}

TEST(WallFile, ReadsTheReferenceStamp) {
  const std::string path = mvp::test::scratchDir() + "/walls.json";
  Wall wall = test::detectedWall(test::face({0, 0}, {4, 0}, {0, 1}), std::nullopt);
  wall.reference_stamp_s = 1234.5678;
  test::writeWalls(path, {wall}, false);
  const std::vector<Wall> walls = readWallFile(path, WallFileKind::kDetected);
  ASSERT_TRUE(walls[0].reference_stamp_s.has_value());
  EXPECT_DOUBLE_EQ(*walls[0].reference_stamp_s, 1234.5678);
}

TEST(WallFile, GroundTruthNeedsVisible) {
  const std::string path = mvp::test::scratchDir() + "/walls_gt.json";
  test::writeWalls(path, {test::groundTruthWall(test::face({0, 0}, {4, 0}, {0, 1}), false)}, true);
  EXPECT_FALSE(readWallFile(path, WallFileKind::kGroundTruth)[0].visible);
  // A detection file is not a ground-truth file: "visible" is missing.
  const std::string detections = mvp::test::scratchDir() + "/walls.json";
  test::writeWalls(detections, {test::detectedWall(test::face({0, 0}, {4, 0}, {0, 1}), std::nullopt)}, false);
  EXPECT_THROW(readWallFile(detections, WallFileKind::kGroundTruth), Error);
}

TEST(WallFile, MalformedEntriesNameFileAndKey) {
  const auto expect_key = [](const std::string& text, const std::string& location) {
    const std::string path = writeText("bad.json", text);
    try {
      readWallFile(path, WallFileKind::kDetected);
      FAIL() << "no error for " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.source(), path);
      EXPECT_EQ(e.location(), location) << e.what();
    }
  };
  expect_key(R"({"walls": [{"p0": [0, 0], "p1": [1], "state": "confirmed"}]})", "key walls[0].p1");
  expect_key(R"({"walls": [{"p0": [0, 0], "p1": [1, 0], "state": "maybe"}]})", "key walls[0].state");
  expect_key(R"({"walls": [{"p0": [0, 0], "p1": [0, 0], "state": "confirmed"}]})", "key walls[0]");
  expect_key(R"({"walls": [{"p0": [0, 0], "p1": [1, 0], "normal": [0, 2], "state": "confirmed"}]})",
             "key walls[0].normal");
  expect_key(R"({"walls": [{"p0": [0, 0], "p1": [1, 0], "state": "confirmed", "plan_face": {"p0": [0, 0]}}]})",
             "key walls[0].plan_face.p1");
  expect_key(R"({"walls": [{"p0": [0, 0], "p1": [1, 0], "state": "confirmed", "reference_stamp_s": "soon"}]})",
             "key walls[0].reference_stamp_s");
  expect_key(R"({"faces": []})", "key walls");
  expect_key(R"({"walls": [)", "byte 12");  // the end of the text
  EXPECT_THROW(readWallFile("/nonexistent/walls.json", WallFileKind::kDetected), Error);
}

}  // namespace
}  // namespace mvp::eval
