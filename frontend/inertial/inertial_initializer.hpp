#pragma once
// Inertial-only initialization (ORB-SLAM3's first IMU initialization step): keyframe poses of an
// up-to-scale visual map (held by tight priors), the IMU preintegrated between consecutive keyframes, and a MAP
// estimate of what vision cannot give: the metric scale, the gravity direction in the visual frame, the
// keyframes' metric velocities and one IMU bias for the window (with a prior keeping it small).
//
// The MAP starts from a closed-form guess (velocities, gravity vector and scale from the linear
// preintegration equations with the bias at its prior, as VINS-Mono's alignment does), then optimizes
// imu_gravity_scale factors with a bias_prior. The result is rejected when the scale is not observable
// (its marginal standard deviation, in log scale, above a bound: too little acceleration), the solver
// fails, or the scale or the bias leave their plausible ranges. A map that knows its scale (a prior
// given in the input) is not rejected for an unobservable scale.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"
#include "factors/imu_preintegrator.hpp"

namespace mvp {

struct InertialInitParams {
  double gravity_magnitude = 9.81;
  // Priors on the window's bias. ORB-SLAM3's first initialization holds the accelerometer bias at zero
  // (information 1e10); with an IMU whose bias is ~0.1 m/s^2 (the Hilti rigs' class) that leaves a
  // misfit the scale absorbs (10 % low in tests/frontend/inertial_initializer_test.cpp), so it is
  // estimated, with a prior of the size such biases have; rotation through the window separates it from
  // the gravity direction.
  double sigma_gyro_bias = 0.1;      // rad/s
  double sigma_accel_bias = 0.05;    // m/s^2
  // Noise of the visual map's keyframe poses (its positions metric): the poses are held by priors of
  // these sigmas rather than fixed.
  double visual_position_sigma_m = 0.002;
  double visual_rotation_sigma_rad = 1e-3;
  double max_log_scale_sigma = 0.1;  // ~10 % scale uncertainty at most; the inertial BA that follows refines it
  double min_scale = 1e-3, max_scale = 1e3;
  double max_accel_bias = 0.5;      // m/s^2; a larger estimate means the window was not informative
  int max_iterations = 100;

  static InertialInitParams fromConfig(const ConfigNode& node);
};

struct InertialInitInput {
  std::vector<SE3> visual_poses;  // T_visual_imu of each keyframe, up to scale, in time order
  // preintegrations[k]: the IMU between keyframes k and k+1 (visual_poses.size() - 1 of them).
  std::vector<std::shared_ptr<const ImuPreintegrator>> preintegrations;
  ImuBias bias_prior;
  // > 0: the visual map is metric already to this log-scale standard deviation (cross-camera seeding), so
  // the scale gets a prior at 1 and is no reason to reject the window: at rest or turning in place the
  // IMU cannot observe it, but gravity and the biases are still estimated.
  double log_scale_prior_sigma = 0.0;
};

struct InertialInitResult {
  bool success = false;
  std::string failure;            // why not, when !success
  double scale = 1.0;             // metric = scale x visual
  double log_scale_sigma = 0.0;   // marginal standard deviation of log(scale)
  // What the IMU alone says of the scale, the prior taken out (Gaussian approximation); equal to
  // log_scale_sigma without a prior. Observed: at most max_log_scale_sigma.
  double imu_log_scale_sigma = 0.0;
  bool scale_observed = false;
  Eigen::Vector3d gravity_visual = Eigen::Vector3d(0, 0, -1);  // unit gravity direction, visual frame
  Eigen::Matrix3d R_world_visual = Eigen::Matrix3d::Identity();  // to a z-up, gravity-aligned frame (no yaw change)
  std::vector<Eigen::Vector3d> velocities_visual;  // metric, visual frame's axes
  ImuBias bias;
  double final_cost = 0.0;
};

InertialInitResult initializeInertial(const InertialInitInput& input, const InertialInitParams& params);

// The smallest rotation taking `gravity_direction` (unit) to -z.
Eigen::Matrix3d gravityAlignment(const Eigen::Vector3d& gravity_direction);

}  // namespace mvp
