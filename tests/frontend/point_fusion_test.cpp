#include "frontend/mapping/point_fusion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numbers>

#include <Eigen/Geometry>
#include <set>

#include "core/geometry/so3.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Keyframes a, b see 300 points with camera 0; c, d stand at a's place turned by 180 degrees, so they
// see the same points with camera 1. Points 0, 3, 6.. are mapped twice (once by a, b in camera 0, once
// by c, d in camera 1); 1, 4, 7.. only by a, b; 2, 5, 8.. only by c, d.
struct Scene {
  Rig rig = test::syntheticRig();
  Map map;
  KeyFrameId a = 0, b = 0, c = 0, d = 0;
  std::map<KeyFrameId, std::vector<std::vector<int>>> truth;  // keyframe -> [camera][keypoint] -> point
  std::size_t duplicated = 0;

  Scene() {
    std::mt19937 rng(11);
    const SE3 T_a(so3::exp(Eigen::Vector3d(0.01, -0.02, 0.4)), Eigen::Vector3d(1, 2, 1.4));
    const SE3 T_b = T_a * SE3(so3::exp(Eigen::Vector3d(0, 0, 5 * kDeg)), Eigen::Vector3d(0.3, 0.05, 0.0));
    // c's camera 1 looks where a's camera 0 does.
    const Eigen::Matrix3d turn = Eigen::Quaterniond::FromTwoVectors(rig.camera(1).T_imu_cam.rotation().col(2),
                                                                    rig.camera(0).T_imu_cam.rotation().col(2))
                                     .toRotationMatrix();
    const SE3 T_c = T_a * SE3(turn, Eigen::Vector3d(0.1, 0.0, 0.02));
    const SE3 T_d = T_c * SE3(so3::exp(Eigen::Vector3d(0, 0, -5 * kDeg)), Eigen::Vector3d(-0.3, 0.0, 0.0));
    std::uniform_real_distribution<double> inc(0.0, 70.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(2.0, 8.0);
    std::vector<Eigen::Vector3d> positions;
    std::vector<cv::Mat> descriptors;
    for (int i = 0; i < 300; ++i) {
      positions.push_back(test::pointInView(rig, 0, T_a, inc(rng), az(rng), depth(rng)));
      descriptors.emplace_back(1, 32, CV_8UC1);
      test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
    }
    test::ViewOptions options;
    options.max_level = 1;
    for (const SE3* T : {&T_a, &T_b, &T_c, &T_d}) {
      KeyFrame kf;
      kf.T_world_imu = *T;
      std::vector<std::vector<int>> views;
      for (int camera = 0; camera < 2; ++camera) {
        test::SyntheticCameraView view = test::observe(rig, camera, *T, positions, descriptors, rng, options);
        kf.cameras.push_back(view.features);
        views.push_back(view.truth);
      }
      const KeyFrameId id = map.addKeyFrame(kf);
      truth[id] = views;
      (T == &T_a ? a : T == &T_b ? b : T == &T_c ? c : d) = id;
    }
    for (int j = 0; j < 300; ++j) {
      const bool by_ab = j % 3 != 2 && mapPair(j, a, b, 0, positions[j], rng);
      const bool by_cd = j % 3 != 1 && mapPair(j, c, d, 1, positions[j], rng);
      if (by_ab && by_cd) ++duplicated;
    }
  }

  std::optional<int> keypointOf(KeyFrameId keyframe, int camera, int point) const {
    const std::vector<int>& view = truth.at(keyframe)[static_cast<std::size_t>(camera)];
    for (std::size_t k = 0; k < view.size(); ++k) {
      if (view[k] == point) return static_cast<int>(k);
    }
    return std::nullopt;
  }

  // A point triangulated (1 cm off) from keyframes x, y in `camera`, when both see it.
  bool mapPair(int j, KeyFrameId x, KeyFrameId y, int camera, const Eigen::Vector3d& position, std::mt19937& rng) {
    const auto kx = keypointOf(x, camera, j), ky = keypointOf(y, camera, j);
    if (!kx || !ky) return false;
    std::normal_distribution<double> noise(0.0, 0.01);
    const MapPointId id = map.addMapPoint(position + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), {x, camera, *kx}, rig);
    map.addObservation(id, {y, camera, *ky});
    map.updateDescriptor(id);
    map.updateNormalAndDistances(id, rig);
    return true;
  }

  int truthOf(const Observation& o) const {
    return truth.at(o.keyframe)[static_cast<std::size_t>(o.camera)][static_cast<std::size_t>(o.keypoint)];
  }
};

TEST(PointFusion, MergesAPointMappedByBothCamerasAndExtendsTracks) {
  Scene s;
  ASSERT_GT(s.duplicated, 60u);
  const std::size_t points_before = s.map.mapPoints().size();
  const PointFusionCounts counts = fuseWithNeighbours(s.map, s.c, {s.a, s.b, s.d}, s.rig, {});
  RecordProperty("merged", std::to_string(counts.merged));
  RecordProperty("observations_added", std::to_string(counts.observations_added));
  EXPECT_GE(counts.merged, s.duplicated * 9 / 10);
  ASSERT_EQ(counts.merges.size(), counts.merged);
  for (const auto& [from, into] : counts.merges) EXPECT_FALSE(s.map.hasMapPoint(from));
  EXPECT_EQ(s.map.mapPoints().size(), points_before - counts.merged);
  EXPECT_GT(counts.observations_added, 100u);

  // Every point's observations are of one true point, and few true points remain mapped twice.
  std::size_t mixed = 0;
  std::map<int, int> points_per_truth;
  std::size_t across_cameras = 0;
  for (const auto& [id, point] : s.map.mapPoints()) {
    std::set<int> truths, cameras;
    for (const Observation& o : point.observations) {
      truths.insert(s.truthOf(o));
      cameras.insert(o.camera);
    }
    if (truths.size() != 1 || *truths.begin() < 0) {
      ++mixed;
      continue;
    }
    ++points_per_truth[*truths.begin()];
    if (cameras.size() == 2) ++across_cameras;
  }
  EXPECT_LE(mixed, s.map.mapPoints().size() / 100);
  std::size_t still_duplicated = 0;
  for (const auto& [j, n] : points_per_truth) still_duplicated += n > 1 ? 1 : 0;
  EXPECT_LE(still_duplicated, s.duplicated / 10);
  EXPECT_GT(across_cameras, s.map.mapPoints().size() / 2);
}

TEST(PointFusion, AMergedPointKeepsTheBetterObservedOneAndAddsItsStatistics) {
  Scene s;
  // Give one of c/d's points a third observation: it must survive the merge with a/b's twin.
  for (const auto& [id, point] : s.map.mapPoints()) {
    if (point.reference.keyframe != s.c) continue;
    const int j = s.truthOf(point.reference);
    if (j % 3 != 0) continue;
    const auto in_b = s.keypointOf(s.b, 1, j);
    if (!in_b || s.map.keyFrame(s.b).points[1][static_cast<std::size_t>(*in_b)]) continue;
    s.map.addObservation(id, {s.b, 1, *in_b});
    s.map.mapPoint(id).visible = 7;
    s.map.mapPoint(id).found = 5;
    fuseWithNeighbours(s.map, s.c, {s.a, s.b, s.d}, s.rig, {});
    ASSERT_TRUE(s.map.hasMapPoint(id));
    EXPECT_GE(s.map.mapPoint(id).observations.size(), 5u);
    EXPECT_GE(s.map.mapPoint(id).found, 6);
    EXPECT_GE(s.map.mapPoint(id).visible, 8);
    return;
  }
  FAIL() << "no point of c seen by b's camera 1";
}

// Two pairs of keyframes 3 m apart, each pair with a 1.5 m baseline, all looking one way. Pair a maps
// landmarks 4-7 m ahead; pair c maps landmarks on the same rays from a1, `depth_factor` times as far,
// with the same descriptors (a repeated texture). From a1 every pair lands on one keypoint.
struct TwoSidedScene {
  Rig rig = test::syntheticRig();
  Map map;
  KeyFrameId a1 = 0, c1 = 0;
  std::size_t landmarks = 0;

  explicit TwoSidedScene(double depth_factor) {
    std::mt19937 rng(5);
    const SE3 T_a1(so3::exp(Eigen::Vector3d(0.0, 0.0, 0.3)), Eigen::Vector3d(0.0, 0.0, 1.4));
    const Eigen::Vector3d along = T_a1.rotation() * rig.camera(0).T_imu_cam.rotation().col(0);
    const Eigen::Vector3d across = T_a1.rotation() * rig.camera(0).T_imu_cam.rotation().col(1);
    const SE3 T_a2(T_a1.rotation(), T_a1.translation() + 1.5 * along);
    const SE3 T_c1(T_a1.rotation(), T_a1.translation() + 3.0 * across);
    const SE3 T_c2(T_a1.rotation(), T_c1.translation() + 1.5 * along);
    const Eigen::Vector3d eye = (T_a1 * rig.camera(0).T_imu_cam).translation();
    std::uniform_real_distribution<double> inc(0.0, 35.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(4.0, 7.0);
    std::vector<Eigen::Vector3d> near, far;
    std::vector<cv::Mat> descriptors;
    for (int i = 0; i < 150; ++i) {
      near.push_back(test::pointInView(rig, 0, T_a1, inc(rng), az(rng), depth(rng)));
      far.push_back(eye + depth_factor * (near.back() - eye));
      descriptors.emplace_back(1, 32, CV_8UC1);
      test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
    }
    test::ViewOptions options;
    options.max_level = 0;
    options.max_flipped_bits = 8;
    const auto side = [&](const SE3& T_1, const SE3& T_2, const std::vector<Eigen::Vector3d>& points) {
      std::vector<test::SyntheticCameraView> views;
      std::vector<KeyFrameId> ids;
      for (const SE3* T : {&T_1, &T_2}) {
        views.push_back(test::observe(rig, 0, *T, points, descriptors, rng, options));
        KeyFrame kf;
        kf.T_world_imu = *T;
        kf.cameras.push_back(views.back().features);
        kf.cameras.push_back(test::observe(rig, 1, *T, points, descriptors, rng, options).features);
        ids.push_back(map.addKeyFrame(kf));
      }
      const auto keypointOf = [](const test::SyntheticCameraView& view, std::size_t j) -> std::optional<int> {
        const auto it = std::find(view.truth.begin(), view.truth.end(), static_cast<int>(j));
        if (it == view.truth.end()) return std::nullopt;
        return static_cast<int>(it - view.truth.begin());
      };
      for (std::size_t j = 0; j < points.size(); ++j) {
        const std::optional<int> k1 = keypointOf(views[0], j), k2 = keypointOf(views[1], j);
        if (!k1 || !k2) continue;
        const MapPointId id = map.addMapPoint(points[j], {ids[0], 0, *k1}, rig);
        map.addObservation(id, {ids[1], 0, *k2});
        map.updateDescriptor(id);
        map.updateNormalAndDistances(id, rig);
      }
      return ids[0];
    };
    a1 = side(T_a1, T_a2, near);
    c1 = side(T_c1, T_c2, far);
    landmarks = near.size();
  }
};

TEST(PointFusion, ConsistentMergesLeaveApartTwinsOnOneRayThatTheOtherSideSeesApart) {
  PointFusionParams consistent;
  consistent.consistent_merges = true;
  TwoSidedScene same(1.0);
  const PointFusionCounts duplicates = fuseWithNeighbours(same.map, same.c1, {same.a1}, same.rig, consistent);
  RecordProperty("merged_same_landmarks", std::to_string(duplicates.merged));
  EXPECT_GE(duplicates.merged, same.landmarks * 7 / 10);
  EXPECT_LE(duplicates.refused_inconsistent, same.landmarks / 20);

  // 1.4 times as far along a1's rays: 1.6-2.8 m apart, seen by c's keyframes where a's points are not.
  TwoSidedScene apart(1.4);
  const std::size_t points_before = apart.map.mapPoints().size();
  const PointFusionCounts twins = fuseWithNeighbours(apart.map, apart.c1, {apart.a1}, apart.rig, consistent);
  RecordProperty("refused_twins", std::to_string(twins.refused_inconsistent));
  EXPECT_GE(twins.refused_inconsistent, apart.landmarks * 7 / 10);
  EXPECT_EQ(twins.merged, 0u);
  EXPECT_EQ(apart.map.mapPoints().size(), points_before);

  // ORB-SLAM3's rule (the default, within one side's neighbours) merges them.
  TwoSidedScene unchecked(1.4);
  const PointFusionCounts merged = fuseWithNeighbours(unchecked.map, unchecked.c1, {unchecked.a1}, unchecked.rig, {});
  EXPECT_GE(merged.merged, twins.refused_inconsistent * 9 / 10);
  EXPECT_EQ(merged.refused_inconsistent, 0u);
}

TEST(PointFusion, ParamsReadTheMatcherOverTheFusionDefaults) {
  const PointFusionParams defaults = PointFusionParams::fromConfig(Config::fromString("{}", "f.yaml").root());
  EXPECT_DOUBLE_EQ(defaults.matcher.radius_px, 3.0);
  EXPECT_EQ(defaults.matcher.max_distance, 50);
  const PointFusionParams set = PointFusionParams::fromConfig(Config::fromString("{matcher: {radius_px: 5}}", "f.yaml").root());
  EXPECT_DOUBLE_EQ(set.matcher.radius_px, 5.0);
  EXPECT_EQ(set.matcher.max_distance, 50);
  EXPECT_FALSE(defaults.consistent_merges);
  EXPECT_TRUE(PointFusionParams::fromConfig(Config::fromString("{consistent_merges: true}", "f.yaml").root()).consistent_merges);
}

}  // namespace
}  // namespace mvp
