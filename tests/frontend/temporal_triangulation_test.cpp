#include "frontend/mapping/temporal_triangulation.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/geometry/so3.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Two keyframes 40 cm apart with a 10 degree turn; 200 points in each camera's hemisphere, 1.5 to 8 m.
struct Scene {
  Rig rig = test::syntheticRig();
  SE3 T_world_a = SE3(so3::exp(Eigen::Vector3d(0.01, 0.02, 0.3)), Eigen::Vector3d(0, 0, 1.4));
  SE3 T_world_b = T_world_a * SE3(so3::exp(Eigen::Vector3d(0, 0, 10 * kDeg)), Eigen::Vector3d(0.4, 0.0, 0.02));
  std::vector<Eigen::Vector3d> positions;
  Map map;
  KeyFrameId a = 0, b = 0;
  std::vector<std::vector<int>> truth_a, truth_b;  // [camera][keypoint] -> point

  Scene() {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> inc(0.0, 95.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(1.5, 8.0);
    std::vector<cv::Mat> descriptors;
    for (int camera = 0; camera < 2; ++camera) {
      for (int i = 0; i < 200; ++i) {
        positions.push_back(test::pointInView(rig, camera, T_world_a, inc(rng), az(rng), depth(rng)));
        descriptors.emplace_back(1, 32, CV_8UC1);
        test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
      }
    }
    test::ViewOptions options;
    options.max_level = 1;
    for (const bool first : {true, false}) {
      KeyFrame kf;
      kf.T_world_imu = first ? T_world_a : T_world_b;
      auto& truth = first ? truth_a : truth_b;
      for (int camera = 0; camera < 2; ++camera) {
        test::SyntheticCameraView view = test::observe(rig, camera, kf.T_world_imu, positions, descriptors, rng, options);
        kf.cameras.push_back(view.features);
        truth.push_back(view.truth);
      }
      (first ? a : b) = map.addKeyFrame(kf);
    }
  }
};

TEST(TemporalTriangulation, CreatesAccuratePointsPerCamera) {
  Scene s;
  const TriangulationCounts counts = triangulateBetweenKeyFrames(s.map, s.a, s.b, s.rig, {});
  ASSERT_EQ(counts.created_per_camera.size(), 2u);
  EXPECT_GT(counts.created_per_camera[0], 100u);
  EXPECT_GT(counts.created_per_camera[1], 100u);
  EXPECT_EQ(counts.created, s.map.mapPoints().size());
  std::size_t wrong = 0;
  std::vector<double> errors;
  for (const auto& [id, point] : s.map.mapPoints()) {
    ASSERT_EQ(point.observations.size(), 2u);
    const Observation& ref = point.reference;
    EXPECT_EQ(ref.keyframe, s.a);
    const int j = s.truth_a[ref.camera][ref.keypoint];
    const Observation& other = point.observations[1];
    EXPECT_EQ(other.camera, ref.camera);  // each camera triangulates on its own
    if (j < 0 || s.truth_b[other.camera][other.keypoint] != j) {
      ++wrong;
      continue;
    }
    const double distance = (s.positions[j] - (s.T_world_a * s.rig.camera(ref.camera).T_imu_cam).translation()).norm();
    errors.push_back((point.position - s.positions[j]).norm() / distance);
  }
  EXPECT_LE(wrong, counts.created / 100);
  ASSERT_FALSE(errors.empty());
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  RecordProperty("median_relative_error", std::to_string(errors[errors.size() / 2]));
  RecordProperty("wrong", std::to_string(wrong));
  RecordProperty("created", std::to_string(counts.created));
  EXPECT_LT(errors[errors.size() / 2], 0.03);  // median error relative to the distance
}

TEST(TemporalTriangulation, LeavesMappedKeypointsAloneAndNeedsABaseline) {
  Scene s;
  const TriangulationCounts first = triangulateBetweenKeyFrames(s.map, s.a, s.b, s.rig, {});
  // Every matched keypoint now observes a point: a second pass creates nothing new.
  const TriangulationCounts again = triangulateBetweenKeyFrames(s.map, s.a, s.b, s.rig, {});
  EXPECT_GT(first.created, 0u);
  EXPECT_EQ(s.map.mapPoints().size(), first.created + again.created);
  EXPECT_LT(again.created, first.created / 10);
  TemporalTriangulationParams far;
  far.min_baseline_m = 1.0;
  EXPECT_EQ(triangulateBetweenKeyFrames(s.map, s.a, s.b, s.rig, far).created, 0u);
}

}  // namespace
}  // namespace mvp
