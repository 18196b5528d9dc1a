#include "frontend/initialization/monocular_map_initializer.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Two rig frames 30 cm apart with a 40 degree turn (beyond the 100 px window without the gyro),
// 400 points in cam0's view 2 to 8 m away, both cameras observed.
struct Scene {
  Rig rig = test::syntheticRig();
  SE3 T_world_a = SE3(so3::exp(Eigen::Vector3d(0.02, -0.01, 0.5)), Eigen::Vector3d(1, 2, 1.4));
  SE3 T_world_b;
  std::vector<Eigen::Vector3d> positions;
  RigFrame a, b;
  std::vector<int> truth_a;

  explicit Scene(const Eigen::Vector3d& translation = Eigen::Vector3d(0.3, 0.05, 0.0))
      : T_world_b(T_world_a * SE3(so3::exp(Eigen::Vector3d(0, 0, 40 * kDeg)), translation)) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> inc(0.0, 95.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(2.0, 8.0);
    std::vector<cv::Mat> descriptors;
    for (int i = 0; i < 400; ++i) {
      positions.push_back(test::pointInView(rig, 0, T_world_a, inc(rng), az(rng), depth(rng)));
      descriptors.emplace_back(1, 32, CV_8UC1);
      test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
    }
    test::ViewOptions options;
    options.max_level = 0;
    for (int camera = 0; camera < 2; ++camera) {
      test::SyntheticCameraView va = test::observe(rig, camera, T_world_a, positions, descriptors, rng, options);
      if (camera == 0) truth_a = va.truth;
      a.cameras.push_back(va.features);
      b.cameras.push_back(test::observe(rig, camera, T_world_b, positions, descriptors, rng, options).features);
    }
    a.t = 1.0;
    b.t = 1.5;
  }

  Eigen::Matrix3d gyroRotation() const { return T_world_a.rotation().transpose() * T_world_b.rotation(); }
};

TEST(MonocularMapInitializer, BuildsTwoKeyFramesAndPointsThatMatchTheSceneUpToScale) {
  const Scene s;
  Map map;
  const MonocularMapInitResult r = initializeMonocularMap(map, s.a, s.b, s.rig, s.gyroRotation(), s.T_world_a, {});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(map.keyFrames().size(), 2u);
  EXPECT_EQ(map.keyFrame(r.second).previous, r.first);
  EXPECT_EQ(map.mapPoints().size(), r.points);
  EXPECT_GT(r.points, 250u);
  // The camera baseline is 1 by convention: scale the truth about camera a's centre to compare.
  const SE3& T_imu_cam = s.rig.camera(0).T_imu_cam;
  const Eigen::Vector3d center_a = (s.T_world_a * T_imu_cam).translation();
  const double scale = ((s.T_world_b * T_imu_cam).translation() - center_a).norm();
  const double rotation_error = so3::log(Eigen::Matrix3d(map.keyFrame(r.second).T_world_imu.rotation().transpose() *
                                                         s.T_world_b.rotation())).norm() / kDeg;
  EXPECT_LT(rotation_error, 0.1);
  std::vector<double> errors;
  std::size_t wrong = 0;
  for (const auto& [id, point] : map.mapPoints()) {
    const int j = s.truth_a[static_cast<std::size_t>(point.reference.keypoint)];
    if (j < 0) {
      ++wrong;
      continue;
    }
    const Eigen::Vector3d estimate = center_a + scale * (point.position - center_a);
    errors.push_back((estimate - s.positions[j]).norm() / (s.positions[j] - center_a).norm());
  }
  EXPECT_LE(wrong, r.points / 100);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  RecordProperty("median_relative_error", std::to_string(errors[errors.size() / 2]));
  EXPECT_LT(errors[errors.size() / 2], 0.05);  // parallax of 2 to 8 degrees, 0.5 px noise
}

TEST(MonocularMapInitializer, TheGyroRotationMultipliesTheMatches) {
  const Scene s;
  Map with_gyro, without_gyro;
  const MonocularMapInitResult a = initializeMonocularMap(with_gyro, s.a, s.b, s.rig, s.gyroRotation(), s.T_world_a, {});
  const MonocularMapInitResult b =
      initializeMonocularMap(without_gyro, s.a, s.b, s.rig, Eigen::Matrix3d::Identity(), s.T_world_a, {});
  EXPECT_GT(a.matches, 2 * b.matches);
}

TEST(MonocularMapInitializer, TheStrategiesAreTriedInTheirOrderAndTheOneUsedIsReported) {
  const Scene s;
  const Config config = Config::fromString("{strategies: [gyro_two_view, two_view]}", "test");
  const MonocularMapInitializerParams params = MonocularMapInitializerParams::fromConfig(config.root());
  Map map;
  const MonocularMapInitResult r = initializeMonocularMap(map, s.a, s.b, s.rig, s.gyroRotation(), s.T_world_a, params);
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.strategy, TwoViewStrategy::kGyroAided);
  EXPECT_GT(r.points, 250u);
  const double rotation_error = so3::log(Eigen::Matrix3d(map.keyFrame(r.second).T_world_imu.rotation().transpose() *
                                                         s.T_world_b.rotation())).norm() / kDeg;
  EXPECT_LT(rotation_error, 0.1);
  Map standard;
  EXPECT_EQ(initializeMonocularMap(standard, s.a, s.b, s.rig, s.gyroRotation(), s.T_world_a, {}).strategy,
            TwoViewStrategy::kStandard);
  EXPECT_THROW(MonocularMapInitializerParams::fromConfig(Config::fromString("{strategies: [seeding]}", "t").root()), Error);
  EXPECT_THROW(MonocularMapInitializerParams::fromConfig(Config::fromString("{strategies: []}", "t").root()), Error);
  const MonocularMapInitializerParams seeded = MonocularMapInitializerParams::fromConfig(
      Config::fromString("{strategies: [cross_camera_seed, gyro_two_view]}", "t").root());
  EXPECT_TRUE(seeded.seed_across_cameras);
  EXPECT_EQ(seeded.strategies, std::vector<TwoViewStrategy>{TwoViewStrategy::kGyroAided});
  EXPECT_FALSE(MonocularMapInitializerParams::fromConfig(Config::fromString("{}", "t").root()).seed_across_cameras);
  // The seeding works on one frame, the others on two: it comes first, and a pair strategy follows it.
  EXPECT_THROW(MonocularMapInitializerParams::fromConfig(
                   Config::fromString("{strategies: [two_view, cross_camera_seed]}", "t").root()),
               Error);
  EXPECT_THROW(MonocularMapInitializerParams::fromConfig(Config::fromString("{strategies: [cross_camera_seed]}", "t").root()),
               Error);
}

TEST(MonocularMapInitializer, APureRotationLeavesTheMapEmpty) {
  const Scene s(Eigen::Vector3d::Zero());
  Map map;
  const MonocularMapInitResult r = initializeMonocularMap(map, s.a, s.b, s.rig, s.gyroRotation(), s.T_world_a, {});
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.failure.empty());
  EXPECT_TRUE(map.keyFrames().empty());
  MonocularMapInitializerParams other;
  other.camera = 5;
  EXPECT_THROW(initializeMonocularMap(map, s.a, s.b, s.rig, s.gyroRotation(), s.T_world_a, other), Error);
}

}  // namespace
}  // namespace mvp
