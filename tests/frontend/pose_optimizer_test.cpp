#include "frontend/tracking/pose_optimizer.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Frame {
  Rig rig = test::syntheticRig();
  SE3 T_world_imu = SE3(so3::exp(Eigen::Vector3d(0.2, -0.1, 0.7)), Eigen::Vector3d(3.0, -1.0, 1.5));
  std::vector<PoseObservation> observations;
  std::vector<bool> outlier;
};

// `per_camera` points in each of the two cameras (up to 100 degrees off-axis, 1 to 15 m), 0.5 px noise,
// levels 0-3, and a fraction `outliers` of the observations moved to a random pixel.
Frame makeFrame(int per_camera, double outliers, std::uint32_t seed) {
  Frame f;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> inc(0.0, 100.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(1.0, 15.0),
      unit(0.0, 1.0), px(0.0, 800.0);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::uniform_int_distribution<int> level(0, 3);
  for (int camera = 0; camera < 2; ++camera) {
    const SE3 T_cam_world = (f.T_world_imu * f.rig.camera(camera).T_imu_cam).inverse();
    for (int i = 0; i < per_camera;) {
      PoseObservation o;
      o.camera = camera;
      o.point_world = test::pointInView(f.rig, camera, f.T_world_imu, inc(rng), az(rng), depth(rng));
      if (!f.rig.camera(camera).model->project(T_cam_world * o.point_world, &o.uv)) continue;
      o.level = level(rng);
      const bool bad = unit(rng) < outliers;
      o.uv = bad ? Eigen::Vector2d(px(rng), px(rng)) : o.uv + Eigen::Vector2d(noise(rng), noise(rng)) * std::pow(1.2, o.level);
      f.observations.push_back(o);
      f.outlier.push_back(bad);
      ++i;
    }
  }
  return f;
}

double rotationErrorDeg(const SE3& a, const SE3& b) {
  return so3::log(Eigen::Matrix3d(a.rotation().transpose() * b.rotation())).norm() / kDeg;
}

TEST(PoseOptimizer, PerturbedPoseConvergesWithTwentyPercentOutliersInBothCameras) {
  const Frame f = makeFrame(150, 0.2, 1);
  // 3 degrees and 15 cm off: a poor motion-model prediction.
  const SE3 start = f.T_world_imu * SE3::exp((Vector6d() << 0.03, -0.035, 0.025, 0.1, -0.08, 0.07).finished());
  const PoseOptimizationResult r = optimizePose(f.rig, start, f.observations, ScalePyramid{}, PoseOptimizerParams{});
  const double rotation_error = rotationErrorDeg(r.T_world_imu, f.T_world_imu);
  const double position_error = (r.T_world_imu.translation() - f.T_world_imu.translation()).norm();
  RecordProperty("rotation_error_deg", std::to_string(rotation_error));
  RecordProperty("position_error_m", std::to_string(position_error));
  EXPECT_LT(rotation_error, 0.05);
  EXPECT_LT(position_error, 0.01);

  int true_inliers = 0, kept = 0, outliers = 0, kept_outliers = 0;
  for (std::size_t i = 0; i < f.observations.size(); ++i) {
    if (f.outlier[i]) {
      ++outliers;
      kept_outliers += r.inliers[i];
    } else {
      ++true_inliers;
      kept += r.inliers[i];
    }
  }
  EXPECT_GT(kept, true_inliers * 9 / 10);
  EXPECT_LE(kept_outliers, outliers / 50 + 1);
  EXPECT_EQ(r.inlier_count, static_cast<std::size_t>(kept + kept_outliers));
}

TEST(PoseOptimizer, BackCameraAloneFixesTheBodyPoseThroughItsExtrinsics) {
  Frame f = makeFrame(120, 0.0, 2);
  std::vector<PoseObservation> back;
  for (const PoseObservation& o : f.observations) {
    if (o.camera == 1) back.push_back(o);
  }
  const SE3 start = f.T_world_imu * SE3::exp((Vector6d() << -0.02, 0.01, 0.02, 0.05, 0.05, -0.05).finished());
  PoseOptimizerParams bearing;
  bearing.residual = ReprojectionResidual::kBearing;
  for (const PoseOptimizerParams& params : {PoseOptimizerParams{}, bearing}) {
    const PoseOptimizationResult r = optimizePose(f.rig, start, back, ScalePyramid{}, params);
    EXPECT_LT(rotationErrorDeg(r.T_world_imu, f.T_world_imu), 0.05);
    EXPECT_LT((r.T_world_imu.translation() - f.T_world_imu.translation()).norm(), 0.01);
  }
}

TEST(PoseOptimizer, ThrowsWithFewerThanThreeObservationsThatProject) {
  const Frame f = makeFrame(2, 0.0, 3);
  std::vector<PoseObservation> three(f.observations.begin(), f.observations.begin() + 3);
  EXPECT_NO_THROW(optimizePose(f.rig, f.T_world_imu, three, ScalePyramid{}, PoseOptimizerParams{}));
  // Straight behind cam0, outside its 100-degree half field of view.
  three[0].camera = 0;
  three[0].point_world = f.T_world_imu * f.rig.camera(0).T_imu_cam * Eigen::Vector3d(0, 0, -5);
  EXPECT_THROW(optimizePose(f.rig, f.T_world_imu, three, ScalePyramid{}, PoseOptimizerParams{}), Error);
}

TEST(PoseOptimizerParams, ReadsYaml) {
  const PoseOptimizerParams p = PoseOptimizerParams::fromConfig(
      Config::fromString("{chi2_threshold: 9.21, rounds: 3, residual: bearing}", "t").root());
  EXPECT_DOUBLE_EQ(p.chi2_threshold, 9.21);
  EXPECT_EQ(p.rounds, 3);
  EXPECT_EQ(p.residual, ReprojectionResidual::kBearing);
  EXPECT_THROW(PoseOptimizerParams::fromConfig(Config::fromString("{residual: angle}", "t").root()), Error);
}

// With 3 observations per camera the pose is weakly held: a tight prior at a shifted pose wins, a
// loose one leaves the observations' own solution, and the inlier test stays on the observations.
TEST(PoseOptimizer, APriorPullsAWeaklyObservedPoseByItsWeight) {
  const Frame f = makeFrame(3, 0.0, 5);
  const SE3 shifted = f.T_world_imu * SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  const PoseOptimizationResult tight =
      optimizePose(f.rig, f.T_world_imu, f.observations, ScalePyramid{}, PoseOptimizerParams{}, PosePrior{shifted, 1e-5, 1e-5});
  EXPECT_LT((tight.T_world_imu.translation() - shifted.translation()).norm(), 1e-3);
  const PoseOptimizationResult loose =
      optimizePose(f.rig, f.T_world_imu, f.observations, ScalePyramid{}, PoseOptimizerParams{}, PosePrior{shifted, 10.0, 10.0});
  const PoseOptimizationResult none = optimizePose(f.rig, f.T_world_imu, f.observations, ScalePyramid{}, PoseOptimizerParams{});
  EXPECT_LT((loose.T_world_imu.translation() - none.T_world_imu.translation()).norm(), 1e-3);
  EXPECT_EQ(loose.inlier_count, f.observations.size());
}

// All observations wrong: the first round runs on them, the later rounds find almost no inliers and stop
// there instead of failing; the caller sees the low inlier count.
TEST(PoseOptimizer, RoundsThatRejectNearlyEverythingStopWithoutFailing) {
  const Frame f = makeFrame(10, 1.0, 8);
  const PoseOptimizationResult r = optimizePose(f.rig, f.T_world_imu, f.observations, ScalePyramid{}, PoseOptimizerParams{});
  EXPECT_LT(r.inlier_count, 5u);
}

}  // namespace
}  // namespace mvp
