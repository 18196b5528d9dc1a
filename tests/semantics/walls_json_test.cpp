#include "semantics/walls_json.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "eval/wall_file.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

// The wall y = 0 from x = 0 to 4, facing +y, fitted with 30 inliers.
FittedWall wallAlongX() {
  FittedWall w;
  w.plane = VerticalPlane{M_PI / 2, 0.0};
  w.p0 = {0, 0};
  w.p1 = {4, 0};
  w.inliers.resize(30);
  return w;
}

TEST(WallsJson, WritesWhatTheEvaluationReads) {
  WallTrackParams params;
  params.confirm_fits = 2;
  WallTracker tracker(params);
  const FittedWall w = wallAlongX();
  tracker.update(3, SE3(), {w});
  tracker.update(5, SE3(), {w});
  FittedWall other = w;
  other.plane = VerticalPlane{0.0, 6.0};
  other.p0 = {6, 0};
  other.p1 = {6, 2};
  tracker.update(6, SE3(), {other});
  const std::string path = test::scratchDir() + "/walls.json";
  writeWallsJson(path, tracker.walls());

  const auto walls = eval::readWallFile(path, eval::WallFileKind::kDetected);
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0].state, "confirmed");
  EXPECT_EQ(walls[1].state, "tentative");
  EXPECT_NEAR(walls[0].face.normal.y(), 1.0, 1e-12);
  EXPECT_NEAR(std::max(walls[0].face.p0.x(), walls[0].face.p1.x()), 4.0, 1e-12);
  EXPECT_NEAR(std::min(walls[0].face.p0.x(), walls[0].face.p1.x()), 0.0, 1e-12);
  EXPECT_FALSE(walls[0].plan_face.has_value());
  EXPECT_EQ(wallsJson(tracker.walls())["walls"][0]["observers"], nlohmann::json({3, 5}));
  EXPECT_FALSE(walls[0].reference_stamp_s.has_value());  // no stamps given
}

TEST(WallsJson, EachWallNamesItsBestSupportedKeyframeAndItsStamp) {
  WallTrackParams params;
  params.confirm_fits = 1;
  WallTracker tracker(params);
  FittedWall weak = wallAlongX(), strong = wallAlongX();
  strong.inliers.resize(60);
  tracker.update(3, SE3(), {weak});
  tracker.update(5, SE3(), {strong});
  const nlohmann::json json = wallsJson(tracker.walls(), {}, {{3, 100.25}, {5, 101.5}});
  ASSERT_EQ(json["walls"].size(), 1u);
  EXPECT_EQ(json["walls"][0]["reference_keyframe"], 5);
  EXPECT_DOUBLE_EQ(json["walls"][0]["reference_stamp_s"].get<double>(), 101.5);
  EXPECT_FALSE(wallsJson(tracker.walls())["walls"][0].contains("reference_stamp_s"));
  EXPECT_FALSE(json["walls"][0].contains("stretches"));  // never judged across keyframes
  tracker.judge([](TrackedWall& wall) {
    wall.stretches = "ss.o";
    return false;
  });
  EXPECT_EQ(wallsJson(tracker.walls())["walls"][0]["stretches"], "ss.o");
}

TEST(WallsJson, AMatchedWallCarriesItsPlanFace) {
  WallTrackParams params;
  params.confirm_fits = 1;
  WallTracker tracker(params);
  tracker.update(3, SE3(), {wallAlongX()});
  WallMatchMessage match;
  match.wall = tracker.walls().front().id;
  match.p0 = {-1, 0.05};
  match.p1 = {6, 0.05};
  match.normal = {0, 1};
  match.wall_class = "exterior";
  const std::string path = test::scratchDir() + "/walls.json";
  writeWallsJson(path, tracker.walls(), {{match.wall, match}});
  const auto walls = eval::readWallFile(path, eval::WallFileKind::kDetected);
  ASSERT_EQ(walls.size(), 1u);
  ASSERT_TRUE(walls[0].plan_face.has_value());
  EXPECT_NEAR(walls[0].plan_face->p1.x(), 6.0, 1e-12);
  EXPECT_EQ(walls[0].plan_face->face_class, "exterior");
}

}  // namespace
}  // namespace mvp
