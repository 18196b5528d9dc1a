#include "frontend/matching/projection_matcher.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Scene {
  Rig rig = test::syntheticRig();
  SE3 T_world_imu = SE3(so3::exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(1.0, 2.0, 1.5));
  std::vector<Eigen::Vector3d> positions;
  std::vector<cv::Mat> descriptors;
  std::vector<double> incidence;
  test::SyntheticCameraView view;
  std::vector<MapPoint> points;  // one per keypoint of the view that observes a point, in keypoint order
  std::vector<int> keypoint_of_point;
};

// `count` points in camera `camera`, incidence uniform in [0, 100] degrees, depth 1.5 to 12 m.
Scene makeScene(int camera, int count, std::uint32_t seed) {
  Scene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> inc(0.0, 100.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(1.5, 12.0);
  for (int i = 0; i < count; ++i) {
    s.incidence.push_back(inc(rng));
    s.positions.push_back(test::pointInView(s.rig, camera, s.T_world_imu, s.incidence.back(), az(rng), depth(rng)));
    cv::Mat d(1, 32, CV_8UC1);
    test::randomDescriptor(rng, d.ptr<unsigned char>());
    s.descriptors.push_back(d);
  }
  s.view = test::observe(s.rig, camera, s.T_world_imu, s.positions, s.descriptors, rng);
  const Eigen::Vector3d center = (s.T_world_imu * s.rig.camera(camera).T_imu_cam).translation();
  for (std::size_t k = 0; k < s.view.truth.size(); ++k) {
    const int j = s.view.truth[k];
    if (j < 0) continue;
    MapPoint p = test::mapPointAt(s.positions[j], s.descriptors[j], center, s.view.features.keypoints[k].octave);
    p.id = static_cast<MapPointId>(j);
    s.points.push_back(p);
    s.keypoint_of_point.push_back(static_cast<int>(k));
  }
  return s;
}

std::vector<const MapPoint*> pointers(const std::vector<MapPoint>& points) {
  std::vector<const MapPoint*> out;
  for (const MapPoint& p : points) out.push_back(&p);
  return out;
}

TEST(ProjectionMatcher, FindsPointsUpToHundredDegreesOffAxisAtAPredictedPose) {
  for (const int camera : {0, 1}) {
    const Scene s = makeScene(camera, 400, 11 + camera);
    ASSERT_GT(s.points.size(), 350u);
    // The prediction is off by 0.5 degrees and 3 cm, as an IMU prediction between frames would be.
    const SE3 predicted = s.T_world_imu * SE3::exp((Vector6d() << 0.005, -0.004, 0.006, 0.02, -0.01, 0.015).finished());
    ProjectionStats stats;
    const std::vector<ProjectionMatch> matches = matchByProjection(
        pointers(s.points), s.view.features, s.rig.camera(camera), predicted, ProjectionMatcherParams{}, nullptr, &stats);
    int correct = 0, correct_beyond_90 = 0;
    for (const ProjectionMatch& m : matches) {
      const bool ok = s.keypoint_of_point[m.point] == m.keypoint;
      correct += ok;
      correct_beyond_90 += ok && s.incidence[s.points[m.point].id] > 90.0 * kDeg;
    }
    const double recall = static_cast<double>(correct) / s.points.size();
    const double precision = static_cast<double>(correct) / matches.size();
    RecordProperty("camera" + std::to_string(camera) + "_recall", std::to_string(recall));
    RecordProperty("camera" + std::to_string(camera) + "_precision", std::to_string(precision));
    EXPECT_GT(recall, 0.9) << "camera " << camera;
    EXPECT_GT(precision, 0.99) << "camera " << camera;
    EXPECT_GT(correct_beyond_90, 5);
    EXPECT_GE(stats.in_view, s.points.size() * 95 / 100);
    EXPECT_EQ(stats.matched, matches.size());
  }
}

TEST(ProjectionMatcher, RatioTestRejectsTwoEquallyGoodCandidates) {
  Scene s = makeScene(0, 1, 3);
  ASSERT_EQ(s.points.size(), 1u);
  // A second keypoint one pixel away with the same descriptor as the true one.
  CameraFeatures& f = s.view.features;
  const int k = s.keypoint_of_point[0];
  cv::KeyPoint twin = f.keypoints[static_cast<std::size_t>(k)];
  twin.pt.x += 1.0f;
  f.keypoints.push_back(twin);
  f.bearings.push_back(f.bearings[static_cast<std::size_t>(k)]);
  cv::vconcat(f.descriptors, f.descriptors.row(k).clone(), f.descriptors);
  f.grid = FeatureGrid(800, 800, 20.0, f.keypoints);
  EXPECT_TRUE(matchByProjection(pointers(s.points), f, s.rig.camera(0), s.T_world_imu, {}).empty());
  ProjectionMatcherParams no_ratio;
  no_ratio.ratio = 1.0;
  EXPECT_EQ(matchByProjection(pointers(s.points), f, s.rig.camera(0), s.T_world_imu, no_ratio).size(), 1u);
}

TEST(ProjectionMatcher, SkipsTakenKeypointsPointsOfTheOtherHemisphereAndOutOfScale) {
  const Scene s = makeScene(0, 100, 5);
  const std::vector<const MapPoint*> all = pointers(s.points);
  // Taken keypoints are not matched again.
  std::vector<bool> taken(s.view.features.size(), true);
  EXPECT_TRUE(matchByProjection(all, s.view.features, s.rig.camera(0), s.T_world_imu, {}, &taken).empty());
  // Points created in front of cam0 are behind cam1 (at most 100 degrees off either axis).
  ProjectionStats stats;
  matchByProjection(all, s.view.features, s.rig.camera(1), s.T_world_imu, {}, nullptr, &stats);
  std::size_t in_overlap = 0;
  for (const MapPoint& p : s.points) in_overlap += s.rig.camera(1).model->inFieldOfView(
      (s.T_world_imu * s.rig.camera(1).T_imu_cam).inverse() * p.position);
  EXPECT_EQ(stats.in_view, in_overlap);
  // A point whose scale range ends far closer than the camera is not searched.
  std::vector<MapPoint> far = s.points;
  for (MapPoint& p : far) p.max_distance = p.min_distance = 1e-3;
  EXPECT_TRUE(matchByProjection(pointers(far), s.view.features, s.rig.camera(0), s.T_world_imu, {}).empty());
}

TEST(ProjectionMatcherParams, ReadsYaml) {
  const Config config = Config::fromString("{radius_px: 7, ratio: 0.9}", "test");
  const ProjectionMatcherParams p = ProjectionMatcherParams::fromConfig(config.root());
  EXPECT_DOUBLE_EQ(p.radius_px, 7.0);
  EXPECT_DOUBLE_EQ(p.ratio, 0.9);
  EXPECT_EQ(p.max_distance, 100);
  EXPECT_THROW(ProjectionMatcherParams::fromConfig(Config::fromString("{ratio: 2}", "test").root()), Error);
}

}  // namespace
}  // namespace mvp
