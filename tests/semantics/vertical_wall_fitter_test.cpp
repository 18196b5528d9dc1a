#include "semantics/vertical_wall_fitter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mvp {
namespace {

// Points on the vertical wall from `a` to `b` (horizontal ends), 0.2-2.8 m high, with Gaussian noise
// along the normal.
void addWall(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int count, double noise, std::mt19937& rng,
             std::vector<Eigen::Vector3d>* points) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, noise);
  const Eigen::Vector2d d = (b - a).normalized(), n(-d.y(), d.x());
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d p = a + u(rng) * (b - a) + g(rng) * n;
    points->emplace_back(p.x(), p.y(), 0.2 + 2.6 * u(rng));
  }
}

void addClutter(int count, std::mt19937& rng, std::vector<Eigen::Vector3d>* points) {
  std::uniform_real_distribution<double> x(-1.0, 9.0), y(-1.0, 7.0), z(0.0, 3.0);
  for (int i = 0; i < count; ++i) points->emplace_back(x(rng), y(rng), z(rng));
}

const FittedWall* wallNear(const std::vector<FittedWall>& walls, double azimuth, double distance) {
  for (const FittedWall& w : walls) {
    if (std::abs(std::remainder(w.plane.azimuth - azimuth, 2 * M_PI)) < 0.01 && std::abs(w.plane.distance - distance) < 0.03) {
      return &w;
    }
  }
  return nullptr;
}

TEST(VerticalWallFitter, RecoversTwoWallsAmongOutliers) {
  std::mt19937 rng(4);
  std::vector<Eigen::Vector3d> points;
  addWall({0, 0}, {8, 0}, 150, 0.02, rng, &points);   // y = 0, seen from y > 0
  addWall({8, 0}, {8, 6}, 120, 0.02, rng, &points);   // x = 8, seen from x < 8
  addClutter(120, rng, &points);                       // ~30% outliers
  const auto walls = fitVerticalWalls(points, {4, 3, 1.3}, WallFitParams{});
  ASSERT_GE(walls.size(), 2u);
  // Normals point at the viewpoint: +y for the first wall (n.p = 0), -x for the second (n.p = -8).
  const FittedWall* south = wallNear(walls, M_PI / 2, 0.0);
  const FittedWall* east = wallNear(walls, M_PI, -8.0);
  ASSERT_NE(south, nullptr);
  ASSERT_NE(east, nullptr);
  EXPECT_LT(south->rms_m, 0.03);
  EXPECT_NEAR((south->p1 - south->p0).norm(), 8.0, 0.3);
  EXPECT_NEAR((east->p1 - east->p0).norm(), 6.0, 0.3);
  EXPECT_GE(south->inliers.size(), 130u);
  EXPECT_GT(south->z_max - south->z_min, 2.0);
}

TEST(VerticalWallFitter, ContiguityCheckSplitsCollinearWallsSeparatedByAGap) {
  std::mt19937 rng(5);
  std::vector<Eigen::Vector3d> points;
  addWall({0, 0}, {3, 0}, 80, 0.01, rng, &points);
  addWall({5, 0}, {9, 0}, 100, 0.01, rng, &points);  // a 2 m door between them
  const auto split = fitVerticalWalls(points, {4, 3, 1.3}, WallFitParams{});
  ASSERT_EQ(split.size(), 2u);
  for (const FittedWall& w : split) EXPECT_LT((w.p1 - w.p0).norm(), 4.2);

  WallFitParams no_check;
  no_check.contiguity_check = false;
  const auto joined = fitVerticalWalls(points, {4, 3, 1.3}, no_check);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_NEAR((joined[0].p1 - joined[0].p0).norm(), 9.0, 0.2);
}

TEST(VerticalWallFitter, BridgesAGapUpToMaxClosedGapOnlyWhenTheCallerFindsItClosed) {
  std::mt19937 rng(6);
  std::vector<Eigen::Vector3d> points;
  addWall({0, 0}, {3, 0}, 60, 0.01, rng, &points);
  addWall({3.9, 0}, {7, 0}, 60, 0.01, rng, &points);  // a 0.9 m gap: a door, or a stretch with no points
  WallFitParams params;
  params.max_closed_gap_m = 1.2;
  std::vector<std::pair<double, double>> asked;  // the gaps' ends along x
  const auto judge = [&](bool open) {
    return [&asked, open](const VerticalPlane& plane, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double z_min,
                          double z_max) {
      EXPECT_NEAR(std::abs(plane.normal().y()), 1.0, 1e-3);
      EXPECT_LT(z_min, z_max);
      asked.emplace_back(std::min(from.x(), to.x()), std::max(from.x(), to.x()));
      return open;
    };
  };
  const auto closed = fitVerticalWalls(points, {4, 3, 1.3}, params, {}, judge(false));
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_NEAR((closed[0].p1 - closed[0].p0).norm(), 7.0, 0.2);
  ASSERT_FALSE(asked.empty());
  EXPECT_NEAR(asked.front().first, 3.0, 0.2);
  EXPECT_NEAR(asked.front().second, 3.9, 0.2);

  EXPECT_EQ(fitVerticalWalls(points, {4, 3, 1.3}, params, {}, judge(true)).size(), 2u);
  EXPECT_EQ(fitVerticalWalls(points, {4, 3, 1.3}, params).size(), 2u);  // nobody to ask: split
  params.max_closed_gap_m = 0.8;  // the gap is longer: split without asking
  asked.clear();
  EXPECT_EQ(fitVerticalWalls(points, {4, 3, 1.3}, params, {}, judge(false)).size(), 2u);
  EXPECT_TRUE(asked.empty());
}

TEST(VerticalWallFitter, AClosedGapIsBridgedOnlyToEnoughPointsBeyondIt) {
  std::mt19937 rng(7);
  std::vector<Eigen::Vector3d> points;
  addWall({0, 0}, {4, 0}, 80, 0.01, rng, &points);
  points.emplace_back(5.0, 0.0, 1.0);  // two stray points past a 1 m stretch without any
  points.emplace_back(5.1, 0.0, 2.0);
  addWall({-4.0, 0}, {-1.0, 0}, 40, 0.01, rng, &points);  // a wall on the far side of a 1 m gap
  WallFitParams params;
  params.min_points_past_closed_gap = 1;  // every closed gap bridged
  const auto closed = [](const VerticalPlane&, const Eigen::Vector2d&, const Eigen::Vector2d&, double, double) {
    return false;
  };
  const auto bridged = fitVerticalWalls(points, {2, 3, 1.3}, params, {}, closed);
  ASSERT_EQ(bridged.size(), 1u);
  EXPECT_NEAR(std::max(bridged[0].p0.x(), bridged[0].p1.x()), 5.1, 0.05);

  params.min_points_past_closed_gap = 3;  // as shipped
  const auto trimmed = fitVerticalWalls(points, {2, 3, 1.3}, params, {}, closed);
  ASSERT_EQ(trimmed.size(), 1u);
  EXPECT_NEAR(std::max(trimmed[0].p0.x(), trimmed[0].p1.x()), 4.0, 0.1);  // the strays are cut off
  EXPECT_NEAR(std::min(trimmed[0].p0.x(), trimmed[0].p1.x()), -4.0, 0.1);  // the wall beyond is not
}

TEST(VerticalWallFitter, ScatteredPointsOnALineAreNoWall) {
  // 30 points spread one every 0.8 m along a line: never a contiguous segment of 20.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 30; ++i) points.emplace_back(0.8 * i, 0.0, 1.0 + 0.02 * i);
  EXPECT_TRUE(fitVerticalWalls(points, {0, 3, 1.3}, WallFitParams{}).empty());
  EXPECT_TRUE(fitVerticalWalls({}, {0, 3, 1.3}, WallFitParams{}).empty());
}

TEST(VerticalWallFitter, ALineOfPointsSeenEdgeOnIsNoWall) {
  // A structure's points smeared in depth along the camera's rays: a line through the camera at (0, 0),
  // every point seen along it.
  std::mt19937 rng(9);
  std::vector<Eigen::Vector3d> points, directions;
  addWall({2, 0.5}, {6, 1.5}, 60, 0.01, rng, &points);
  for (const Eigen::Vector3d& p : points) directions.push_back(p.normalized());  // from the camera at the origin
  const Eigen::Vector3d viewpoint(0, -1, 1.3);
  WallFitParams no_test;
  no_test.max_view_angle_deg = 90.0;
  no_test.max_incidence_deg = 90.0;
  WallFitParams params = no_test;
  params.max_view_angle_deg = 75.0;
  ASSERT_EQ(fitVerticalWalls(points, viewpoint, no_test, directions).size(), 1u);
  EXPECT_TRUE(fitVerticalWalls(points, viewpoint, params, directions).empty());
  // Without viewing directions there is no test.
  EXPECT_EQ(fitVerticalWalls(points, viewpoint, params).size(), 1u);
  // From a keyframe on the line itself the fit is seen edge-on, whatever the points' directions.
  WallFitParams from_keyframe = no_test;
  from_keyframe.max_incidence_deg = 75.0;
  EXPECT_EQ(fitVerticalWalls(points, {3, 3, 1.3}, from_keyframe).size(), 1u);
  EXPECT_TRUE(fitVerticalWalls(points, {0, 0, 1.3}, from_keyframe).empty());
  // A wall seen from in front, at up to 60 deg off its normal, passes.
  std::vector<Eigen::Vector3d> wall, seen;
  addWall({0, 3}, {6, 3}, 60, 0.01, rng, &wall);
  std::uniform_real_distribution<double> angle(-M_PI / 3, M_PI / 3);
  for (std::size_t i = 0; i < wall.size(); ++i) seen.emplace_back(std::sin(angle(rng)), std::cos(angle(rng)), 0.1);
  const auto walls = fitVerticalWalls(wall, {3, 0, 1.3}, params, seen);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_LT(walls[0].view_angle_deg, 60.0);
  seen.pop_back();
  EXPECT_THROW(fitVerticalWalls(wall, {3, 0, 1.3}, params, seen), std::invalid_argument);
}

TEST(VerticalWallFitter, TheFarFaceOfAPartitionIsNoWallOfAKeyframeBehindIt) {
  // A 0.15 m partition along y = 3: its far face (y = 3.15) was mapped from the room beyond (points seen
  // from +y) and is still in the local map of a keyframe at y = 0.
  std::mt19937 rng(12);
  std::vector<Eigen::Vector3d> far_face, near_face;
  addWall({0, 3.15}, {6, 3.15}, 60, 0.01, rng, &far_face);
  addWall({0, 3.0}, {6, 3.0}, 60, 0.01, rng, &near_face);
  // Viewing directions run from the cameras to the points.
  const std::vector<Eigen::Vector3d> from_beyond(far_face.size(), Eigen::Vector3d(0, -1, 0));
  const std::vector<Eigen::Vector3d> from_here(near_face.size(), Eigen::Vector3d(0, 1, 0));
  const Eigen::Vector3d keyframe(3, 0, 1.3);
  EXPECT_TRUE(fitVerticalWalls(far_face, keyframe, WallFitParams{}, from_beyond).empty());
  // Mapped from beyond, the keyframe there fits it facing +y.
  const auto beyond = fitVerticalWalls(far_face, {3, 5, 1.3}, WallFitParams{}, from_beyond);
  ASSERT_EQ(beyond.size(), 1u);
  EXPECT_NE(wallNear(beyond, M_PI / 2, 3.15), nullptr);
  // With both faces mapped the keyframe fits the one it sees, facing it: y = 3, normal -y (n.p = -3).
  std::vector<Eigen::Vector3d> both = far_face, directions = from_beyond;
  both.insert(both.end(), near_face.begin(), near_face.end());
  directions.insert(directions.end(), from_here.begin(), from_here.end());
  const auto walls = fitVerticalWalls(both, keyframe, WallFitParams{}, directions);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_NE(wallNear(walls, -M_PI / 2, -3.0), nullptr);
}

TEST(VerticalWallFitter, AFailedBestPlaneDoesNotEndTheSearch) {
  // A dense, 0.5 m short patch of collinear points (a door frame's edge) holds more inliers than the
  // real wall beside it, so its plane is the best one; too short to be a wall, it must not hide the wall.
  std::mt19937 rng(9);
  std::vector<Eigen::Vector3d> points;
  addWall({6, 1}, {6, 1.5}, 60, 0.005, rng, &points);
  addWall({0, 4}, {5, 4}, 40, 0.01, rng, &points);
  const auto walls = fitVerticalWalls(points, {3, 2, 1.3}, WallFitParams{});
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_NE(wallNear(walls, -M_PI / 2, -4.0), nullptr);  // y = 4, facing the viewpoint (-y)
  WallFitParams give_up_at_once;
  give_up_at_once.max_rejections = 0;
  EXPECT_TRUE(fitVerticalWalls(points, {3, 2, 1.3}, give_up_at_once).empty());
}

TEST(VerticalWallFitter, SameSeedSameWalls) {
  std::mt19937 rng(6);
  std::vector<Eigen::Vector3d> points;
  addWall({0, 0}, {8, 0}, 100, 0.02, rng, &points);
  addClutter(60, rng, &points);
  const auto a = fitVerticalWalls(points, {4, 3, 1.3}, WallFitParams{});
  const auto b = fitVerticalWalls(points, {4, 3, 1.3}, WallFitParams{});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].inliers, b[i].inliers);
}

}  // namespace
}  // namespace mvp
