#include "factors/imu_preintegrator.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include <Eigen/Geometry>

#include "core/geometry/so3.hpp"

namespace mvp {

PreintegrationParams PreintegrationParams::fromNoise(const ImuNoise& noise, double gravity_magnitude) {
  PreintegrationParams params;
  params.gyro_noise_density = noise.gyro_noise_density;
  params.accel_noise_density = noise.accel_noise_density;
  params.gyro_random_walk = noise.gyro_random_walk;
  params.accel_random_walk = noise.accel_random_walk;
  params.gravity = Eigen::Vector3d(0.0, 0.0, -gravity_magnitude);
  return params;
}

Eigen::Matrix3d PreintegratedImu::correctedDeltaR(const ImuBias& bias) const {
  return dR * so3::exp(dR_dbg * (bias.gyro - linearization_bias.gyro));
}

Eigen::Vector3d PreintegratedImu::correctedDeltaV(const ImuBias& bias) const {
  return dv + dv_dbg * (bias.gyro - linearization_bias.gyro) + dv_dba * (bias.accel - linearization_bias.accel);
}

Eigen::Vector3d PreintegratedImu::correctedDeltaP(const ImuBias& bias) const {
  return dp + dp_dbg * (bias.gyro - linearization_bias.gyro) + dp_dba * (bias.accel - linearization_bias.accel);
}

ImuPreintegrator::ImuPreintegrator(const PreintegrationParams& params, const ImuBias& linearization_bias)
    : params_(params) {
  if (!(params.gyro_noise_density > 0.0) || !(params.accel_noise_density > 0.0)) {
    throw Error("imu preintegration", "noise", "gyro and accel noise densities must be positive");
  }
  if (!params.gravity.allFinite() || !linearization_bias.gyro.allFinite() || !linearization_bias.accel.allFinite()) {
    throw Error("imu preintegration", "", "gravity and linearization bias must be finite");
  }
  result_.linearization_bias = linearization_bias;
  result_.gravity = params.gravity;
}

void ImuPreintegrator::integrate(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !gyro.allFinite() || !accel.allFinite()) {
    throw Error("imu preintegration", "", "measurement is not finite or dt is not positive (dt " + std::to_string(dt) + ")");
  }
  measurements_.push_back({gyro, accel, dt});
  step(measurements_.back());
}

void ImuPreintegrator::step(const Measurement& m) {
  PreintegratedImu& r = result_;
  const double dt = m.dt;
  const double dt2 = dt * dt;
  const Eigen::Vector3d w = m.gyro - r.linearization_bias.gyro;
  const Eigen::Vector3d a = m.accel - r.linearization_bias.accel;
  const Eigen::Matrix3d dR_step = so3::exp(w * dt);
  const Eigen::Matrix3d Jr_step = so3::rightJacobian(w * dt);
  const Eigen::Matrix3d dR_a_hat = r.dR * so3::hat(a);

  // Covariance: x_{k+1} = A x_k + B_g n_g + B_a n_a, discrete noise variance density^2 / dt.
  Eigen::Matrix<double, 9, 9> A = Eigen::Matrix<double, 9, 9>::Identity();
  A.block<3, 3>(0, 0) = dR_step.transpose();
  A.block<3, 3>(3, 0) = -dR_a_hat * dt;
  A.block<3, 3>(6, 0) = -0.5 * dR_a_hat * dt2;
  A.block<3, 3>(6, 3) = Eigen::Matrix3d::Identity() * dt;
  Eigen::Matrix<double, 9, 3> Bg = Eigen::Matrix<double, 9, 3>::Zero();
  Bg.block<3, 3>(0, 0) = Jr_step * dt;
  Eigen::Matrix<double, 9, 3> Ba = Eigen::Matrix<double, 9, 3>::Zero();
  Ba.block<3, 3>(3, 0) = r.dR * dt;
  Ba.block<3, 3>(6, 0) = 0.5 * r.dR * dt2;
  const double var_g = params_.gyro_noise_density * params_.gyro_noise_density / dt;
  const double var_a = params_.accel_noise_density * params_.accel_noise_density / dt;
  r.covariance = A * r.covariance * A.transpose() + var_g * Bg * Bg.transpose() + var_a * Ba * Ba.transpose();

  // Bias Jacobians, each from the previous step's values (order matters).
  r.dp_dba += r.dv_dba * dt - 0.5 * r.dR * dt2;
  r.dp_dbg += r.dv_dbg * dt - 0.5 * dR_a_hat * r.dR_dbg * dt2;
  r.dv_dba -= r.dR * dt;
  r.dv_dbg -= dR_a_hat * r.dR_dbg * dt;
  r.dR_dbg = dR_step.transpose() * r.dR_dbg - Jr_step * dt;

  // Increments.
  r.dp += r.dv * dt + 0.5 * r.dR * a * dt2;
  r.dv += r.dR * a * dt;
  // Renormalizing through the quaternion keeps dR a rotation over thousands of steps, cheaply.
  r.dR = Eigen::Quaterniond(r.dR * dR_step).normalized().toRotationMatrix();
  r.dt += dt;
}

void ImuPreintegrator::integrateSamples(const std::vector<ImuSample>& samples, double t0, double t1) {
  if (!(t1 > t0)) throw Error("imu preintegration", "", "interval end must be after its start");
  if (samples.size() < 2 || samples.front().t > t0 || samples.back().t < t1) {
    throw Error("imu preintegration", "",
                "the IMU samples do not cover [" + std::to_string(t0) + ", " + std::to_string(t1) + "]");
  }
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double start = std::max(samples[k].t, t0);
    const double end = std::min(samples[k + 1].t, t1);
    if (!(end > start)) continue;
    const ImuSample a = interpolateImu(samples[k], samples[k + 1], start);
    const ImuSample b = interpolateImu(samples[k], samples[k + 1], end);
    integrate(0.5 * (a.gyro + b.gyro), 0.5 * (a.accel + b.accel), end - start);
  }
}

void ImuPreintegrator::reintegrate(const ImuBias& linearization_bias) {
  result_ = PreintegratedImu();
  result_.linearization_bias = linearization_bias;
  result_.gravity = params_.gravity;
  for (const Measurement& m : measurements_) step(m);
}

ImuPreintegrator ImuPreintegrator::concatenate(const ImuPreintegrator& first, const ImuPreintegrator& second) {
  ImuPreintegrator joined(first.params_, first.result_.linearization_bias);
  for (const Measurement& m : first.measurements_) joined.integrate(m.gyro, m.accel, m.dt);
  for (const Measurement& m : second.measurements_) joined.integrate(m.gyro, m.accel, m.dt);
  return joined;
}

double ImuPreintegrator::biasChange(const ImuBias& bias) const {
  return std::max((bias.gyro - result_.linearization_bias.gyro).cwiseAbs().maxCoeff(),
                  (bias.accel - result_.linearization_bias.accel).cwiseAbs().maxCoeff());
}

NavState ImuPreintegrator::predict(const NavState& state_i, const ImuBias& bias) const {
  const PreintegratedImu& r = result_;
  NavState j;
  j.t = state_i.t + r.dt;
  j.R_world_imu = so3::orthonormalize(state_i.R_world_imu * r.correctedDeltaR(bias));
  j.v_world = state_i.v_world + r.gravity * r.dt + state_i.R_world_imu * r.correctedDeltaV(bias);
  j.p_world = state_i.p_world + state_i.v_world * r.dt + 0.5 * r.gravity * r.dt * r.dt +
              state_i.R_world_imu * r.correctedDeltaP(bias);
  return j;
}

}  // namespace mvp
