#include "semantics/wall_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace mvp {
namespace {

// A 12 x 8 x 3 m room: map points on its four walls, floor and ceiling, and on a 1 m box of clutter.
struct Room {
  std::vector<Eigen::Vector3d> points;
  std::vector<SemanticClass> truth;
};

Room room() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  Room r;
  auto add = [&](const Eigen::Vector3d& p, SemanticClass c) {
    r.points.push_back(p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    r.truth.push_back(c);
  };
  for (int i = 0; i < 200; ++i) {
    add({12 * u(rng), 0.0, 3 * u(rng)}, SemanticClass::Wall);
    add({12 * u(rng), 8.0, 3 * u(rng)}, SemanticClass::Wall);
    add({0.0, 8 * u(rng), 3 * u(rng)}, SemanticClass::Wall);
    add({12.0, 8 * u(rng), 3 * u(rng)}, SemanticClass::Wall);
  }
  for (int i = 0; i < 400; ++i) {
    add({12 * u(rng), 8 * u(rng), 0.0}, SemanticClass::Floor);
    add({12 * u(rng), 8 * u(rng), 3.0}, SemanticClass::Ceiling);
  }
  for (int i = 0; i < 80; ++i) add({6 + u(rng), 4.0, u(rng)}, SemanticClass::Other);  // the box's front face
  return r;
}

// The segmenter's labels: 8 % random confusions, and floor points within 0.4 m of a wall labelled wall
// half of the time (boundary bleed-through).
SemanticClass noisyLabel(const Room& r, std::size_t i, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d& p = r.points[i];
  const double to_wall = std::min({p.x(), 12.0 - p.x(), p.y(), 8.0 - p.y()});
  if (r.truth[i] == SemanticClass::Floor && to_wall < 0.4 && u(rng) < 0.5) return SemanticClass::Wall;
  if (u(rng) < 0.08) return r.truth[i] == SemanticClass::Wall ? SemanticClass::Other : SemanticClass::Wall;
  return r.truth[i];
}

std::vector<TrackedWall> runThroughRoom(const WallDetectorParams& params) {
  const Room r = room();
  WallDetector detector(params);
  std::mt19937 rng(5);
  std::vector<Eigen::Vector3d> viewing_sum(r.points.size(), Eigen::Vector3d::Zero());
  std::vector<MapPointPosition> local;
  for (std::size_t i = 0; i < r.points.size(); ++i) local.push_back({i, r.points[i]});
  int frame = 0;
  // A walk around the room's middle, 3 frames per keyframe, 24 keyframes.
  for (int kf = 0; kf < 24; ++kf) {
    for (int f = 0; f < 3; ++f, ++frame) {
      const double a = 2 * M_PI * frame / 72.0;
      const Eigen::Vector3d camera(6 + 3.5 * std::cos(a), 4 + 2 * std::sin(a), 1.3);
      std::vector<LabelledObservation> seen;
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        if ((r.points[i] - camera).norm() > 7.0) continue;
        viewing_sum[i] += (r.points[i] - camera).normalized();  // from the camera to the point
        seen.push_back({i, r.points[i], camera, viewing_sum[i].normalized(), noisyLabel(r, i, rng)});
      }
      detector.observe(seen);
      if (f == 2) detector.keyframe(static_cast<std::uint64_t>(kf), SE3(Eigen::Matrix3d::Identity(), camera), camera, local);
    }
  }
  std::vector<TrackedWall> confirmed;
  for (const TrackedWall* w : detector.tracker().confirmed()) confirmed.push_back(*w);
  return confirmed;
}

bool isRoomWall(const TrackedWall& w) {
  const Eigen::Vector3d n = w.plane.normal();
  // Normals point into the room: +y at y = 0, -y at y = 8, +x at x = 0, -x at x = 12.
  const double along_y = n.dot(Eigen::Vector3d::UnitY()), along_x = n.dot(Eigen::Vector3d::UnitX());
  if (along_y > 0.999) return std::abs(w.plane.distance - 0.0) < 0.05;
  if (along_y < -0.999) return std::abs(w.plane.distance + 8.0) < 0.05;
  if (along_x > 0.999) return std::abs(w.plane.distance - 0.0) < 0.05;
  if (along_x < -0.999) return std::abs(w.plane.distance + 12.0) < 0.05;
  return false;
}

TEST(WallDetector, FindsTheFourWallsOfARoomAndNothingElse) {
  const auto confirmed = runThroughRoom(WallDetectorParams{});
  EXPECT_EQ(confirmed.size(), 4u);
  for (const TrackedWall& w : confirmed) {
    EXPECT_TRUE(isRoomWall(w)) << "azimuth " << w.plane.azimuth << " distance " << w.plane.distance;
    EXPECT_GE(w.measurements.size(), 3u);
  }
}

// A row of 60 wall-labelled points on y = 2 (x 0..4), seen from (2, 0, 1.3). At each of 8 keyframes that
// camera's sight lines end on `ending` of them and `through` more pass the row to points 3 m behind it:
// too few at any one keyframe for the per-fit check (5), so only the tally across keyframes can tell.
// Returns the confirmed walls and the rejected ones.
std::pair<std::size_t, std::size_t> wallsAfterSightLines(int through, int ending) {
  WallDetector detector{WallDetectorParams{}};
  const Eigen::Vector3d camera(2, 0, 1.3);
  std::vector<MapPointPosition> row;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d p(0.05 + 3.9 * i / 59.0, 2.0, 0.5 + 2.0 * ((i * 7) % 60) / 60.0);
    row.push_back({static_cast<std::uint64_t>(i), p, (p - camera).normalized()});
  }
  for (int k = 0; k < 5; ++k) {
    std::vector<LabelledObservation> seen;
    for (const MapPointPosition& p : row) seen.push_back({p.point, p.position_w, camera, p.viewing_normal_w, SemanticClass::Wall});
    detector.observe(seen);
  }
  for (std::uint64_t kf = 0; kf < 8; ++kf) {
    std::vector<SightLine> lines;
    for (int i = 0; i < ending; ++i) lines.push_back({camera, row[static_cast<std::size_t>(i * 2)].position_w});
    for (int i = 0; i < through; ++i) lines.push_back({camera, Eigen::Vector3d(0.8 + 0.8 * i, 5.0, 1.3)});
    detector.keyframe(kf, SE3(Eigen::Matrix3d::Identity(), camera), camera, row, lines);
  }
  const auto& walls = detector.tracker().walls();
  return {detector.tracker().confirmed().size(),
          std::count_if(walls.begin(), walls.end(), [](const TrackedWall& w) { return w.state == WallState::Rejected; })};
}

TEST(WallDetector, DropsAWallThatTheSightLinesOfItsKeyframesPassThrough) {
  using Walls = std::pair<std::size_t, std::size_t>;
  EXPECT_EQ(wallsAfterSightLines(0, 20), Walls(1, 0));
  // Lines through 0.75 m of it (x 1.5-2.2): a door in a wall.
  EXPECT_EQ(wallsAfterSightLines(3, 20), Walls(1, 0));
  // Through 1 m of it, and ending on only 0.5 m: open space. Its re-fits keep joining the rejected wall
  // instead of starting a new one.
  EXPECT_EQ(wallsAfterSightLines(4, 4), Walls(0, 1));
}

TEST(WallDetector, RejectsAWallThatCrossesABetterSupportedOne) {
  for (const bool check : {false, true}) {
    WallDetectorParams params;
    params.crossing.enabled = check;
    WallDetector detector{params};
    const Eigen::Vector3d camera(2, 0, 1.3);
    std::vector<MapPointPosition> points;
    const auto add = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, int count) {
      for (int i = 0; i < count; ++i) {
        const Eigen::Vector2d q = a + (b - a) * i / (count - 1.0);
        const Eigen::Vector3d p(q.x(), q.y(), 0.5 + 2.0 * ((i * 7) % count) / count);
        points.push_back({points.size(), p, (p - camera).normalized()});
      }
    };
    add({0.05, 2.0}, {3.95, 2.0}, 60);  // the wall
    add({0.5, 1.0}, {3.5, 3.0}, 30);    // a diagonal through it, an X
    std::vector<LabelledObservation> seen;
    for (const MapPointPosition& p : points) seen.push_back({p.point, p.position_w, camera, p.viewing_normal_w, SemanticClass::Wall});
    for (int k = 0; k < 5; ++k) detector.observe(seen);
    for (std::uint64_t kf = 0; kf < 4; ++kf) detector.keyframe(kf, SE3(Eigen::Matrix3d::Identity(), camera), camera, points);
    const auto confirmed = detector.tracker().confirmed();
    ASSERT_EQ(confirmed.size(), check ? 1u : 2u);
    if (check) {
      EXPECT_NEAR(std::abs(confirmed[0]->plane.normal().y()), 1.0, 1e-3);  // the wall stays
      EXPECT_EQ(detector.wallsCrossingStronger(), 1u);
    }
  }
}

// Two runs of wall points on y = 2 (x 0-3 and 3.9-7), a 0.9 m gap between them, fitted from (3.5, 0, 1.3)
// whose sight lines pass `through` times through the gap to points 3 m behind it. The walls fitted.
std::size_t wallsFittedAcrossAGap(int through, int min_through_gap = 1) {
  WallDetectorParams params;
  params.occlusion.min_through_gap = min_through_gap;
  WallDetector detector{params};
  const Eigen::Vector3d camera(3.5, 0, 1.3);
  std::vector<MapPointPosition> row;
  for (int i = 0; i < 60; ++i) {
    const double x = i < 30 ? 3.0 * i / 29.0 : 3.9 + 3.1 * (i - 30) / 29.0;
    const Eigen::Vector3d p(x, 2.0, 0.5 + 2.0 * ((i * 7) % 30) / 30.0);
    row.push_back({static_cast<std::uint64_t>(i), p, (p - camera).normalized()});
  }
  for (int k = 0; k < 5; ++k) {
    std::vector<LabelledObservation> seen;
    for (const MapPointPosition& p : row) seen.push_back({p.point, p.position_w, camera, p.viewing_normal_w, SemanticClass::Wall});
    detector.observe(seen);
  }
  std::vector<SightLine> lines;
  for (int i = 0; i < through; ++i) lines.push_back({camera, Eigen::Vector3d(3.4 + 0.1 * i, 5.0, 1.3)});
  return detector.keyframe(0, SE3(Eigen::Matrix3d::Identity(), camera), camera, row, lines).size();
}

TEST(WallDetector, BridgesAGapInAWallUnlessSightLinesPassThroughIt) {
  EXPECT_EQ(wallsFittedAcrossAGap(0), 1u);
  EXPECT_EQ(wallsFittedAcrossAGap(1), 2u);     // one line through it: a door
  EXPECT_EQ(wallsFittedAcrossAGap(1, 2), 1u);  // unless one line may be a triangulation outlier
  EXPECT_EQ(wallsFittedAcrossAGap(3, 2), 2u);
}

TEST(WallDetector, AFusedPointCarriesItsLabelsOver) {
  WallDetector detector{WallDetectorParams{}};
  const Eigen::Vector3d point(3.0, 0.0, 1.5), camera(0.0, 0.0, 1.3);
  const Eigen::Vector3d view = (point - camera).normalized();
  std::vector<LabelledObservation> seen;
  for (int i = 0; i < 4; ++i) seen.push_back({7, point, camera, view, SemanticClass::Wall});
  seen.push_back({9, point, camera, view, SemanticClass::Wall});
  detector.observe(seen);
  EXPECT_TRUE(detector.isWallPoint(7));
  EXPECT_FALSE(detector.isWallPoint(9));  // withheld
  WallDetectorParams off;
  off.labels.carry_over_fused = false;
  WallDetector forgetting{off};
  forgetting.observe(seen);
  detector.mergePoints({{7, 9}, {42, 9}});  // 42 was never labelled
  forgetting.mergePoints({{7, 9}});
  EXPECT_FALSE(detector.isWallPoint(7));
  EXPECT_TRUE(detector.isWallPoint(9));
  EXPECT_FALSE(forgetting.isWallPoint(9));  // still withheld: 7's labels went with it
}

TEST(WallDetector, ConfigReadsEveryPart) {
  const Config config = Config::fromString(
      "labels: {saturation: 7}\nfit: {inlier_threshold_m: 0.04, max_closed_gap_m: 1.2, min_points_past_closed_gap: 4}\ntrack: {confirm_fits: 4}\n"
      "occlusion: {min_through_gap: 3, gap_window_keyframes: 4, split_at_doors: false, door_min_m: 0.9,\n"
      "  door_min_open: 3, door_min_piece_m: 1.5}\ncrossing: {enabled: false}\n"
      "local_radius_m: 6\n",
      "w.yaml");
  const WallDetectorParams p = WallDetectorParams::fromConfig(config.root());
  EXPECT_EQ(p.labels.saturation, 7);
  EXPECT_DOUBLE_EQ(p.fit.inlier_threshold_m, 0.04);
  EXPECT_DOUBLE_EQ(p.fit.max_closed_gap_m, 1.2);
  EXPECT_EQ(p.fit.min_points_past_closed_gap, 4);
  EXPECT_EQ(p.occlusion.min_through_gap, 3);
  EXPECT_EQ(p.occlusion.gap_window_keyframes, 4);
  EXPECT_FALSE(p.occlusion.split_at_doors);
  EXPECT_DOUBLE_EQ(p.occlusion.door_min_m, 0.9);
  EXPECT_EQ(p.occlusion.door_min_open, 3);
  EXPECT_DOUBLE_EQ(p.occlusion.door_min_piece_m, 1.5);
  EXPECT_FALSE(p.crossing.enabled);
  EXPECT_EQ(p.track.confirm_fits, 4);
  EXPECT_DOUBLE_EQ(p.local_radius_m, 6.0);
  EXPECT_NO_THROW(config.rejectUnusedKeys());
}

}  // namespace
}  // namespace mvp
