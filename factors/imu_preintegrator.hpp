#pragma once
// On-manifold IMU preintegration (Forster et al., "On-Manifold Preintegration for Real-Time
// Visual-Inertial Odometry", TRO 2017) between two keyframes i and j: the relative rotation, velocity and
// position increments in the frame of i, their 9x9 covariance [dR, dv, dp] and their Jacobians with
// respect to the bias, so a small bias change is applied to first order without re-integrating.
// The raw measurements are kept: after a large bias change the owner calls reintegrate().
// The increments do not depend on the poses, so after a pose correction the factor is simply evaluated
// at the corrected states (predict() gives the state at j that the increments imply).
#include <Eigen/Core>
#include <vector>

#include "core/imu.hpp"
#include "core/imu_strapdown.hpp"

namespace mvp {

struct PreintegrationParams {
  double gyro_noise_density = 0.0;   // rad/s/sqrt(Hz)
  double accel_noise_density = 0.0;  // m/s^2/sqrt(Hz)
  double gyro_random_walk = 0.0;     // rad/s^2/sqrt(Hz), for the bias_random_walk factor
  double accel_random_walk = 0.0;    // m/s^3/sqrt(Hz)
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // world frame, z up

  // From the rig's IMU noise, gravity along -z with the given magnitude.
  static PreintegrationParams fromNoise(const ImuNoise& noise, double gravity_magnitude = 9.81);
};

// The preintegrated increments and what the factor needs of them (a value snapshot).
struct PreintegratedImu {
  double dt = 0.0;
  Eigen::Matrix3d dR = Eigen::Matrix3d::Identity();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();  // [dR, dv, dp]
  Eigen::Matrix3d dR_dbg = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d dv_dbg = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d dv_dba = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d dp_dbg = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d dp_dba = Eigen::Matrix3d::Zero();
  ImuBias linearization_bias;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};

  // First-order bias correction for `bias` (against the linearization bias).
  Eigen::Matrix3d correctedDeltaR(const ImuBias& bias) const;
  Eigen::Vector3d correctedDeltaV(const ImuBias& bias) const;
  Eigen::Vector3d correctedDeltaP(const ImuBias& bias) const;
};

class ImuPreintegrator {
 public:
  ImuPreintegrator(const PreintegrationParams& params, const ImuBias& linearization_bias);

  // One interval of `dt` seconds with constant (already averaged) measurements.
  void integrate(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt);
  // The samples over [t0, t1] (time-sorted, covering it): the ends are interpolated and each interval
  // uses the mean of its two samples (midpoint rule). Throws mvp::Error when the samples do not cover it.
  void integrateSamples(const std::vector<ImuSample>& samples, double t0, double t1);
  // Integrates the stored measurements again about a new linearization bias.
  void reintegrate(const ImuBias& linearization_bias);
  // The IMU over two consecutive intervals, `first`'s measurements then `second`'s, integrated about
  // `first`'s linearization bias (ORB-SLAM3's MergePrevious: the link that replaces two when the
  // keyframe between them is culled). Both must share their noise parameters.
  static ImuPreintegrator concatenate(const ImuPreintegrator& first, const ImuPreintegrator& second);
  // Distance of `bias` from the linearization bias, max over the six components; owners reintegrate
  // when it grows past what the first-order correction covers.
  double biasChange(const ImuBias& bias) const;

  const PreintegratedImu& result() const { return result_; }
  const PreintegrationParams& params() const { return params_; }
  std::size_t measurementCount() const { return measurements_.size(); }

  // The state at j implied by the increments, from the state at i (first-order bias correction).
  NavState predict(const NavState& state_i, const ImuBias& bias) const;

 private:
  struct Measurement {
    Eigen::Vector3d gyro;
    Eigen::Vector3d accel;
    double dt;
  };
  void step(const Measurement& m);

  PreintegrationParams params_;
  PreintegratedImu result_;
  std::vector<Measurement> measurements_;
};

}  // namespace mvp
