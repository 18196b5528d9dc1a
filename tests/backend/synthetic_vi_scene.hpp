#pragma once
// A synthetic visual-inertial scene for backend tests and the BA benchmark (header-only so the benchmark
// executable can use it without the test support library): the rig of two back-to-back Kannala-Brandt
// fisheye cameras, a smooth analytic body trajectory with exact IMU samples, and map points on the walls,
// floor and ceiling of a room around it.
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "core/camera/kannala_brandt.hpp"
#include "core/geometry/se3.hpp"
#include "core/imu.hpp"
#include "core/imu_strapdown.hpp"
#include "core/rig.hpp"

namespace mvp::test {

// Cameras look along +x (cam0) and -x (cam1) of the IMU, 2 cm either side, ~200 degree lenses.
inline Rig backToBackRig() {
  Rig rig;
  const auto model = std::make_shared<KannalaBrandt>(720, 720, std::array<double, 4>{190.0, 190.0, 360.0, 360.0},
                                                     std::array<double, 4>{0.01, -0.004, 0.001, -0.0002},
                                                     100.0 * std::numbers::pi / 180.0);
  Eigen::Matrix3d R_imu_cam0;  // camera z = imu x, camera x = -imu y, camera y = -imu z
  R_imu_cam0 << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  rig.cameras.push_back({"cam0", model, SE3(R_imu_cam0, Eigen::Vector3d(0.02, 0.0, 0.0)), 0.0, {}});
  rig.cameras.push_back({"cam1", model, SE3(turn * R_imu_cam0, Eigen::Vector3d(-0.02, 0.0, 0.0)), 0.0, {}});
  // A good MEMS IMU (of the Hilti rigs' class).
  rig.imu.gyro_noise_density = 2e-4;
  rig.imu.accel_noise_density = 2e-3;
  rig.imu.gyro_random_walk = 2e-5;
  rig.imu.accel_random_walk = 2e-4;
  rig.imu.rate_hz = 1000.0;
  return rig;
}

struct BodyState {
  SE3 T_world_body;
  Eigen::Vector3d velocity;        // world
  Eigen::Vector3d angular_rate;    // body
  Eigen::Vector3d specific_force;  // body
};

// Position on a wavy ellipse, rotation Rz(yaw) Ry(pitch) Rx(roll) with small roll/pitch oscillations;
// every derivative is analytic so the IMU samples are exact.
inline BodyState bodyStateAt(double t) {
  const double w = 2.0 * std::numbers::pi / 12.0;
  const Eigen::Vector3d p(4.0 * std::sin(w * t), 3.0 * (1.0 - std::cos(w * t)), 0.2 * std::sin(2.0 * w * t));
  const Eigen::Vector3d v(4.0 * w * std::cos(w * t), 3.0 * w * std::sin(w * t), 0.4 * w * std::cos(2.0 * w * t));
  const Eigen::Vector3d a(-4.0 * w * w * std::sin(w * t), 3.0 * w * w * std::cos(w * t),
                          -0.8 * w * w * std::sin(2.0 * w * t));
  const double yaw = 0.3 * t + 0.5 * std::sin(0.7 * t), yaw_rate = 0.3 + 0.35 * std::cos(0.7 * t);
  const double pitch = 0.1 * std::sin(1.1 * t), pitch_rate = 0.11 * std::cos(1.1 * t);
  const double roll = 0.08 * std::sin(1.3 * t), roll_rate = 0.104 * std::cos(1.3 * t);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d R = Rz * Ry * Rx;
  BodyState s;
  s.T_world_body = SE3(R, p);
  s.velocity = v;
  s.angular_rate = (Ry * Rx).transpose() * Eigen::Vector3d(0, 0, yaw_rate) +
                   Rx.transpose() * Eigen::Vector3d(0, pitch_rate, 0) + Eigen::Vector3d(roll_rate, 0, 0);
  s.specific_force = R.transpose() * (a - Eigen::Vector3d(0.0, 0.0, -9.81));
  return s;
}

// The same state as a navigation state (IMU = body).
inline NavState navStateAt(double t) {
  const BodyState s = bodyStateAt(t);
  NavState state;
  state.t = t;
  state.R_world_imu = s.T_world_body.rotation();
  state.p_world = s.T_world_body.translation();
  state.v_world = s.velocity;
  return state;
}

// Exact samples at `rate_hz` over [t0, t1] (both ends included), with a constant bias added.
inline std::vector<ImuSample> imuSamples(double t0, double t1, double rate_hz, const ImuBias& bias) {
  std::vector<ImuSample> samples;
  const int n = static_cast<int>(std::ceil((t1 - t0) * rate_hz));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(t1, t0 + k / rate_hz);
    const BodyState s = bodyStateAt(t);
    samples.push_back({t, s.angular_rate + bias.gyro, s.specific_force + bias.accel});
  }
  return samples;
}

// Points on the walls, floor and ceiling of the room [-3, 8] x [-3, 10] x [-1.5, 3].
inline std::vector<Eigen::Vector3d> roomPoints(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d lo(-3.0, -3.0, -1.5), hi(8.0, 10.0, 3.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const int face = i % 6;
    p[face / 2] = face % 2 == 0 ? lo[face / 2] : hi[face / 2];
    points.push_back(p);
  }
  return points;
}

}  // namespace mvp::test
