#include "tests/support/synthetic_dataset.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry/so3.hpp"

namespace fs = std::filesystem;

namespace mvp::test {
namespace {

const Eigen::Vector3d kGravity(0, 0, -9.81);

Eigen::Vector3d rotationVector(double t) {
  return Eigen::Vector3d(0.3 * std::sin(0.7 * t), 0.25 * std::sin(0.9 * t + 0.5), 0.6 * std::sin(0.31 * t));
}

Eigen::Vector3d position(double t) {
  return Eigen::Vector3d(3.0 * std::sin(0.2 * t), 2.0 * std::cos(0.15 * t), 1.2 + 0.1 * std::sin(1.1 * t));
}

Eigen::Vector3d acceleration(double t) {
  return Eigen::Vector3d(-3.0 * 0.04 * std::sin(0.2 * t), -2.0 * 0.0225 * std::cos(0.15 * t),
                         -0.1 * 1.21 * std::sin(1.1 * t));
}

std::string kalibrCamera(int index, const SE3& T_imu_cam) {
  const Eigen::Matrix4d T = T_imu_cam.inverse().matrix();
  char buffer[2048];
  std::snprintf(buffer, sizeof(buffer),
                "cam%d:\n  T_cam_imu:\n"
                "    - [%.17g, %.17g, %.17g, %.17g]\n    - [%.17g, %.17g, %.17g, %.17g]\n"
                "    - [%.17g, %.17g, %.17g, %.17g]\n    - [0.0, 0.0, 0.0, 1.0]\n"
                "  camera_model: pinhole\n  distortion_coeffs: [0.03, -0.02, 0.003, -0.0005]\n"
                "  distortion_model: equidistant\n  intrinsics: [100.0, 100.0, 160.0, 160.0]\n"
                "  resolution: [320, 320]\n  timeshift_cam_imu: 0.0\n",
                index, T(0, 0), T(0, 1), T(0, 2), T(0, 3), T(1, 0), T(1, 1), T(1, 2), T(1, 3), T(2, 0), T(2, 1),
                T(2, 2), T(2, 3));
  return buffer;
}

}  // namespace

SE3 AnalyticMotion::T_world_imu(double t) const { return SE3(so3::exp(rotationVector(t)), position(t)); }

Eigen::Vector3d AnalyticMotion::velocity(double t) const {
  return Eigen::Vector3d(3.0 * 0.2 * std::cos(0.2 * t), -2.0 * 0.15 * std::sin(0.15 * t), 0.1 * 1.1 * std::cos(1.1 * t));
}

ImuSample AnalyticMotion::imu(double t) const {
  // Body rate from a central difference of R(t): its O(h^2) error (~1e-10 rad/s) is far below anything
  // a test here measures.
  constexpr double h = 1e-5;
  const Eigen::Matrix3d R = so3::exp(rotationVector(t));
  const Eigen::Matrix3d R_dot = (so3::exp(rotationVector(t + h)) - so3::exp(rotationVector(t - h))) / (2 * h);
  ImuSample sample;
  sample.t = t;
  sample.gyro = so3::vee(R.transpose() * R_dot);
  sample.accel = R.transpose() * (acceleration(t) - kGravity);
  return sample;
}

SE3 syntheticT_imu_cam(int camera) {
  // cam0 looks along -y_imu, cam1 along +y_imu, 4 cm apart: the Hilti arrangement.
  Eigen::Matrix3d R;
  if (camera == 0) {
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  } else {
    R << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  }
  return SE3(R, Eigen::Vector3d(-0.015, camera == 0 ? -0.012 : 0.028, 0.02));
}

std::vector<StampedPose> writeSyntheticDataset(const std::string& dir, const SyntheticDatasetOptions& options,
                                               const AnalyticMotion& motion) {
  fs::create_directories(dir + "/imu0");
  fs::create_directories(dir + "/calib");
  {
    std::ofstream imu(dir + "/imu0/data.csv");
    imu << "#timestamp [ns],w_x [rad/s],w_y [rad/s],w_z [rad/s],a_x [m/s^2],a_y [m/s^2],a_z [m/s^2]\n";
    const double t_start = options.t0 - options.imu_lead_s;
    const long count = std::lround((options.duration_s + options.imu_lead_s + 0.5) * options.imu_rate_hz);
    char line[512];
    for (long i = 0; i <= count; ++i) {
      const std::int64_t t_ns = std::llround(t_start * 1e9) + std::llround(i * 1e9 / options.imu_rate_hz);
      const ImuSample s = motion.imu(t_ns * 1e-9);
      std::snprintf(line, sizeof(line), "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<long long>(t_ns),
                    s.gyro.x(), s.gyro.y(), s.gyro.z(), s.accel.x(), s.accel.y(), s.accel.z());
      imu << line;
    }
  }
  const cv::Mat image(32, 32, CV_8UC1, cv::Scalar(128));
  std::vector<StampedPose> ground_truth;
  const long frames = std::lround(options.duration_s * options.camera_rate_hz);
  for (int camera = 0; camera < 2; ++camera) {
    const std::string cam_dir = dir + "/cam" + std::to_string(camera);
    fs::create_directories(cam_dir + "/data");
    std::ofstream csv(cam_dir + "/data.csv");
    csv << "#timestamp [ns],filename\n";
    for (long i = 0; i <= frames; ++i) {
      const std::int64_t t_ns = std::llround(options.t0 * 1e9) + std::llround(i * 1e9 / options.camera_rate_hz);
      const std::string name = std::to_string(t_ns) + ".png";
      csv << t_ns << "," << name << "\n";
      cv::imwrite(cam_dir + "/data/" + name, image);
      if (camera == 0) ground_truth.push_back({t_ns * 1e-9, motion.T_world_imu(t_ns * 1e-9) * syntheticT_imu_cam(0)});
    }
  }
  std::ofstream(dir + "/calib/kalibr_imucam_chain.yaml")
      << "%YAML:1.0\n" << kalibrCamera(0, syntheticT_imu_cam(0)) << kalibrCamera(1, syntheticT_imu_cam(1));
  std::ofstream(dir + "/calib/kalibr_imu_chain.yaml")
      << "%YAML:1.0\nimu0:\n  accelerometer_noise_density: 0.002\n  accelerometer_random_walk: 0.001\n"
         "  gyroscope_noise_density: 0.0005\n  gyroscope_random_walk: 0.0004\n  update_rate: 1000\n";
  writeTum(dir + "/groundtruth.tum", ground_truth);
  if (options.write_init_pose) {
    const double t_anchor = ground_truth.front().t + options.anchor_after_s;
    writeTum(dir + "/init_pose.tum", {{t_anchor, motion.T_world_imu(t_anchor) * syntheticT_imu_cam(0)}});
  }
  return ground_truth;
}

}  // namespace mvp::test
