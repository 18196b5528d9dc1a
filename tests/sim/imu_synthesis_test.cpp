#include "sim/imu_synthesis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/imu_strapdown.hpp"
#include "core/rig.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::sim {
namespace {

const Eigen::Vector3d kGravity(0, 0, -9.81);

// Integrates `imu` with the project's strapdown step from the true state at sample `first` for `seconds`,
// returning the largest position error against the trajectory.
double strapdownError(const SmoothTrajectory& trajectory, const SynthesizedImu& imu, std::size_t first, double seconds) {
  const MotionState m = trajectory.state(imu.samples[first].t);
  NavState state;
  state.t = imu.samples[first].t;
  state.R_world_imu = m.T_world_imu.rotation();
  state.p_world = m.T_world_imu.translation();
  state.v_world = m.velocity_world;
  double worst = 0;
  for (std::size_t k = first + 1; k < imu.samples.size() && imu.samples[k].t <= state.t + seconds + 1e-9;) {
    state = propagate(state, imu.samples[k - 1], imu.samples[k], ImuBias{}, kGravity);
    worst = std::max(worst, (state.p_world - trajectory.pose(state.t).translation()).norm());
    ++k;
  }
  return worst;
}

ImuSynthesisOptions noiseFree() {
  ImuSynthesisOptions options;
  options.noise.rate_hz = 1000;
  options.noise_scale = 0.0;
  return options;
}

TEST(ImuSynthesis, NoiseFreeImuFollowsAnAnalyticTrajectory) {
  std::vector<StampedPose> poses;
  for (int i = 0; i <= 1200; ++i) {
    const double t = 0.01 * i;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.6 * std::sin(0.5 * t), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                              Eigen::AngleAxisd(0.2 * std::sin(1.3 * t), Eigen::Vector3d::UnitX()).toRotationMatrix();
    poses.push_back({t, SE3(R, Eigen::Vector3d(std::sin(0.4 * t) * 3, 1.2 * t, 1.2 + 0.02 * std::sin(11 * t)))});
  }
  const SmoothTrajectory trajectory = SmoothTrajectory::fit(poses, {});
  const SynthesizedImu imu = synthesizeImu(trajectory, 0.5, 11.5, noiseFree(), 1);
  EXPECT_LT(strapdownError(trajectory, imu, 0, 10.0), 0.01);
}

// The consistency requirement, on a replayed real trajectory.
TEST(ImuSynthesis, NoiseFreeImuOnARealReplayFollowsGroundTruthWithinFiveCentimetresOverTenSeconds) {
  MVP_SHARED_DATA_OR_SKIP(tum, "hilti2026/groundtruth/floor_2_2025-05-05_run_1.txt");
  MVP_SHARED_DATA_OR_SKIP(calib, "hilti2026/calibration/kalibr_imucam_chain.yaml");
  const Rig rig = loadKalibrRig(calib, test::sharedDataPath("hilti2026/calibration/kalibr_imu_chain.yaml"));
  const std::vector<StampedPose> reference = readTum(tum);
  const RigCamera& cam0 = rig.camera(0);
  const SmoothTrajectory trajectory = SmoothTrajectory::fitCam0Reference(reference, cam0.T_imu_cam, cam0.time_shift_s, {});
  double worst = 0;
  // Three 10 s windows: the start, the middle and late in the run.
  for (const double offset : {2.0, 80.0, 150.0}) {
    const double t0 = reference.front().t + offset;
    const SynthesizedImu imu = synthesizeImu(trajectory, t0, t0 + 10.5, noiseFree(), 1);
    worst = std::max(worst, strapdownError(trajectory, imu, 0, 10.0));
  }
  std::printf("noise-free IMU strapdown over 10 s on floor_2 replay: max position error %.4f m\n", worst);
  EXPECT_LT(worst, 0.05);
}

TEST(ImuSynthesis, DiscreteNoiseMatchesTheContinuousDensities) {
  std::vector<StampedPose> still;
  for (int i = 0; i <= 200; ++i) still.push_back({0.1 * i, SE3()});
  const SmoothTrajectory trajectory = SmoothTrajectory::fit(still, {});
  ImuSynthesisOptions options;
  options.noise = {0.0005, 0.0, 0.0025, 0.0, 1000.0};  // densities only, no random walk
  const SynthesizedImu imu = synthesizeImu(trajectory, 1.0, 19.0, options, 3);
  Eigen::Vector3d gyro_sq = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sq = Eigen::Vector3d::Zero();
  for (const ImuSample& s : imu.samples) {
    gyro_sq += s.gyro.cwiseAbs2();
    accel_sq += (s.accel - Eigen::Vector3d(0, 0, 9.81)).cwiseAbs2();
  }
  const double n = static_cast<double>(imu.samples.size());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(gyro_sq[k] / n), 0.0005 * std::sqrt(1000.0), 0.0005 * std::sqrt(1000.0) * 0.03);
    EXPECT_NEAR(std::sqrt(accel_sq[k] / n), 0.0025 * std::sqrt(1000.0), 0.0025 * std::sqrt(1000.0) * 0.03);
  }
}

TEST(ImuSynthesis, BiasRandomWalkGrowsWithTheSquareRootOfTime) {
  std::vector<StampedPose> still;
  for (int i = 0; i <= 110; ++i) still.push_back({1.0 * i, SE3()});
  const SmoothTrajectory trajectory = SmoothTrajectory::fit(still, {});
  ImuSynthesisOptions options;
  options.noise = {0.0, 0.001, 0.0, 0.002, 100.0};  // 100 Hz keeps the 40 runs fast
  // Across seeds, the bias after T seconds has standard deviation sigma_rw * sqrt(T).
  double gyro_sq = 0;
  double accel_sq = 0;
  const int runs = 40;
  for (int seed = 0; seed < runs; ++seed) {
    const SynthesizedImu imu = synthesizeImu(trajectory, 0.0, 100.0, options, static_cast<std::uint64_t>(seed));
    gyro_sq += imu.biases.back().gyro.squaredNorm() / 3.0;
    accel_sq += imu.biases.back().accel.squaredNorm() / 3.0;
  }
  EXPECT_NEAR(std::sqrt(gyro_sq / runs), 0.001 * 10.0, 0.001 * 10.0 * 0.2);
  EXPECT_NEAR(std::sqrt(accel_sq / runs), 0.002 * 10.0, 0.002 * 10.0 * 0.2);
}

TEST(ImuSynthesis, IsDeterministicPerSeed) {
  std::vector<StampedPose> still;
  for (int i = 0; i <= 20; ++i) still.push_back({0.1 * i, SE3()});
  const SmoothTrajectory trajectory = SmoothTrajectory::fit(still, {});
  ImuSynthesisOptions options;
  options.noise = {0.0005, 0.0003, 0.0025, 0.001, 1000.0};
  const SynthesizedImu a = synthesizeImu(trajectory, 0.0, 1.0, options, 5);
  const SynthesizedImu b = synthesizeImu(trajectory, 0.0, 1.0, options, 5);
  const SynthesizedImu c = synthesizeImu(trajectory, 0.0, 1.0, options, 6);
  EXPECT_EQ(a.samples.back().gyro, b.samples.back().gyro);
  EXPECT_NE(a.samples.back().gyro, c.samples.back().gyro);
  EXPECT_EQ(a.samples.size(), 1001u);
}

}  // namespace
}  // namespace mvp::sim
