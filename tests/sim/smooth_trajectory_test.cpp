#include "sim/smooth_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/so3.hpp"
#include "core/rig.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::sim {
namespace {

TEST(SmoothTrajectory, AngularRateAndAccelerationAreTheDerivativesOfThePose) {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 300; ++i) {
    const double t = 0.01 * i;
    const Eigen::Vector3d w(0.3 * std::sin(t), 0.5 * std::cos(0.7 * t), 1.0 * t);
    poses.push_back({t, SE3(so3::exp(w), Eigen::Vector3d(std::sin(t), t * t, 0.1 * t))});
  }
  const SmoothTrajectory trajectory = SmoothTrajectory::fit(poses, {});
  const double h = 1e-4;
  for (double t = 0.3; t < 2.7; t += 0.21) {
    const MotionState m = trajectory.state(t);
    const Eigen::Matrix3d R0 = trajectory.pose(t - h).rotation();
    const Eigen::Matrix3d R1 = trajectory.pose(t + h).rotation();
    const Eigen::Vector3d omega = so3::log(R0.transpose() * R1) / (2 * h);
    EXPECT_LT((omega - m.omega_imu).norm(), 1e-3);
    const Eigen::Vector3d v = (trajectory.pose(t + h).translation() - trajectory.pose(t - h).translation()) / (2 * h);
    EXPECT_LT((v - m.velocity_world).norm(), 1e-4);
  }
}

// The replay requirement: the fitted motion follows the real reference within 2 cm RMS over the
// reference times, while its occasional ~11 cm jumps are smoothed (so the maximum may reach ~10 cm).
TEST(SmoothTrajectory, ReplayOfTheRealReferenceIsWithinTwoCentimetresRms) {
  MVP_SHARED_DATA_OR_SKIP(tum, "hilti2026/groundtruth/floor_1_2025-05-05_run_1.txt");
  MVP_SHARED_DATA_OR_SKIP(calib, "hilti2026/calibration/kalibr_imucam_chain.yaml");
  const Rig rig = loadKalibrRig(calib, test::sharedDataPath("hilti2026/calibration/kalibr_imu_chain.yaml"));
  const std::vector<StampedPose> reference = readTum(tum);
  const RigCamera& cam0 = rig.camera(0);
  const SmoothTrajectory trajectory = SmoothTrajectory::fitCam0Reference(reference, cam0.T_imu_cam, cam0.time_shift_s, {});
  double sum = 0;
  double worst = 0;
  double worst_angle = 0;
  for (const StampedPose& p : reference) {
    const SE3 fitted = trajectory.pose(p.t + cam0.time_shift_s) * cam0.T_imu_cam;
    const double e = (fitted.translation() - p.pose.translation()).norm();
    sum += e * e;
    worst = std::max(worst, e);
    worst_angle = std::max(worst_angle, so3::log(fitted.rotation().transpose() * p.pose.rotation()).norm());
  }
  const double rms = std::sqrt(sum / reference.size());
  std::printf("replay floor_1: position RMS %.4f m, max %.4f m, max rotation %.2f deg\n", rms, worst,
              worst_angle * 180 / M_PI);
  EXPECT_LT(rms, 0.02);
  EXPECT_LT(worst, 0.12);
  EXPECT_LT(worst_angle * 180 / M_PI, 5.0);
}

}  // namespace
}  // namespace mvp::sim

namespace mvp::sim {
namespace {

// The reference's occasional ~11 cm pose-to-pose jumps must be smoothed over, not followed: followed, a
// jump would put a spike of tens of m/s^2 into the synthetic accelerometer.
TEST(SmoothTrajectory, ReplayAccelerationStaysWithinHandheldWalkingBounds) {
  MVP_SHARED_DATA_OR_SKIP(calib, "hilti2026/calibration/kalibr_imucam_chain.yaml");
  const Rig rig = loadKalibrRig(calib, test::sharedDataPath("hilti2026/calibration/kalibr_imu_chain.yaml"));
  const RigCamera& cam0 = rig.camera(0);
  double largest_step = 0;
  for (const char* run : {"floor_1_2025-05-05_run_1", "floor_2_2025-05-05_run_1", "floor_2_2025-10-28_run_1"}) {
    const std::vector<StampedPose> reference =
        readTum(test::sharedDataPath(std::string("hilti2026/groundtruth/") + run + ".txt"));
    const SmoothTrajectory trajectory =
        SmoothTrajectory::fitCam0Reference(reference, cam0.T_imu_cam, cam0.time_shift_s, {});
    double worst_step = 0, worst_accel = 0, worst_rate = 0, sum = 0, worst_error = 0;
    for (std::size_t i = 1; i < reference.size(); ++i) {
      worst_step = std::max(worst_step, (reference[i].pose.translation() - reference[i - 1].pose.translation()).norm());
    }
    for (const StampedPose& p : reference) {
      const double e = ((trajectory.pose(p.t + cam0.time_shift_s) * cam0.T_imu_cam).translation() - p.pose.translation()).norm();
      sum += e * e;
      worst_error = std::max(worst_error, e);
    }
    for (double t = trajectory.startTime(); t < trajectory.endTime(); t += 0.001) {
      const MotionState m = trajectory.state(t);
      worst_accel = std::max(worst_accel, m.accel_world.norm());
      worst_rate = std::max(worst_rate, m.omega_imu.norm());
    }
    std::printf("%s: largest step %.3f m; fit RMS %.4f m, max %.4f m; max |a| %.2f m/s^2, max |w| %.2f rad/s\n", run,
                worst_step, std::sqrt(sum / reference.size()), worst_error, worst_accel, worst_rate);
    largest_step = std::max(largest_step, worst_step);
    EXPECT_LT(std::sqrt(sum / reference.size()), 0.02) << run;
    EXPECT_LT(worst_error, 0.12) << run;
    EXPECT_LT(worst_accel, 10.0) << run;
    EXPECT_LT(worst_rate, 9.0) << run;  // floor_2_2025-10-28 turns at up to 8 rad/s
  }
  EXPECT_GT(largest_step, 0.08);  // the references do have jumps to smooth
}

}  // namespace
}  // namespace mvp::sim
