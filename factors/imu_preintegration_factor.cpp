#include "factors/imu_preintegration_factor.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "core/geometry/so3.hpp"
#include "core/variables/pose3_manifold.hpp"
#include "factors/config_reading.hpp"

namespace mvp {
namespace {

using Matrix96 = Eigen::Matrix<double, 9, 6, Eigen::RowMajor>;
using Matrix93 = Eigen::Matrix<double, 9, 3, Eigen::RowMajor>;

}  // namespace

Eigen::Matrix<double, 9, 9> imuSqrtInformation(const Eigen::Matrix<double, 9, 9>& covariance) {
  const Eigen::Matrix<double, 9, 9> symmetric = 0.5 * (covariance + covariance.transpose());
  const Eigen::LLT<Eigen::Matrix<double, 9, 9>> cov_llt(symmetric);
  if (cov_llt.info() != Eigen::Success || !symmetric.allFinite()) {
    throw Error("imu_preintegration factor", "covariance", "preintegrated covariance is not positive definite");
  }
  // covariance = L L^T, so covariance^-1 = L^-T L^-1 and U = L^-1 whitens; make it upper triangular
  // through the Cholesky factor of the information matrix.
  const Eigen::Matrix<double, 9, 9> information = cov_llt.solve(Eigen::Matrix<double, 9, 9>::Identity());
  const Eigen::LLT<Eigen::Matrix<double, 9, 9>> info_llt(0.5 * (information + information.transpose()));
  return info_llt.matrixU();
}

ImuPreintegrationCost* ImuPreintegrationCost::Create(const PreintegratedImu& preintegrated) {
  return new ImuPreintegrationCost(preintegrated);
}

ImuPreintegrationCost::ImuPreintegrationCost(const PreintegratedImu& preintegrated)
    : pre_(preintegrated), sqrt_information_(imuSqrtInformation(preintegrated.covariance)) {}

bool ImuPreintegrationCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const double* xi = parameters[0];
  const double* xj = parameters[3];
  const Eigen::Quaterniond qi(xi[3], xi[0], xi[1], xi[2]), qj(xj[3], xj[0], xj[1], xj[2]);
  const Eigen::Matrix3d Ri = qi.toRotationMatrix(), Rj = qj.toRotationMatrix();
  const Eigen::Map<const Eigen::Vector3d> pi(xi + 4), pj(xj + 4);
  const Eigen::Map<const Eigen::Vector3d> vi(parameters[1]), vj(parameters[4]);
  const Eigen::Map<const Eigen::Vector3d> bg(parameters[2]), ba(parameters[2] + 3);
  const double dt = pre_.dt;

  const Eigen::Vector3d dbg = bg - pre_.linearization_bias.gyro;
  const Eigen::Vector3d dba = ba - pre_.linearization_bias.accel;
  const Eigen::Vector3d bias_rotation = pre_.dR_dbg * dbg;
  const Eigen::Matrix3d dR = pre_.dR * so3::exp(bias_rotation);
  const Eigen::Vector3d dv = pre_.dv + pre_.dv_dbg * dbg + pre_.dv_dba * dba;
  const Eigen::Vector3d dp = pre_.dp + pre_.dp_dbg * dbg + pre_.dp_dba * dba;

  const Eigen::Matrix3d RiT = Ri.transpose();
  const Eigen::Matrix3d error_rotation = dR.transpose() * RiT * Rj;
  const Eigen::Vector3d r_R = so3::log(Eigen::Quaterniond(error_rotation));
  const Eigen::Vector3d v_body = RiT * (vj - vi - pre_.gravity * dt);
  const Eigen::Vector3d p_body = RiT * (pj - pi - vi * dt - 0.5 * pre_.gravity * dt * dt);

  Eigen::Matrix<double, 9, 1> r;
  r << r_R, v_body - dv, p_body - dp;
  Eigen::Map<Eigen::Matrix<double, 9, 1>>{residuals} = sqrt_information_ * r;
  if (!jacobians) return true;

  const Eigen::Matrix3d Jr_inv = so3::rightJacobianInverse(r_R);
  if (jacobians[0]) {
    Matrix96 J = Matrix96::Zero();
    J.block<3, 3>(0, 0) = -Jr_inv * Rj.transpose() * Ri;
    J.block<3, 3>(3, 0) = so3::hat(v_body);
    J.block<3, 3>(6, 0) = so3::hat(p_body);
    J.block<3, 3>(6, 3) = -Eigen::Matrix3d::Identity();
    liftPoseJacobian<9>(xi, Matrix96(sqrt_information_ * J), jacobians[0]);
  }
  if (jacobians[1]) {
    Matrix93 J = Matrix93::Zero();
    J.block<3, 3>(3, 0) = -RiT;
    J.block<3, 3>(6, 0) = -RiT * dt;
    Eigen::Map<Matrix93>{jacobians[1]} = sqrt_information_ * J;
  }
  if (jacobians[2]) {
    Matrix96 J = Matrix96::Zero();
    J.block<3, 3>(0, 0) = -Jr_inv * so3::exp(-r_R) * so3::rightJacobian(bias_rotation) * pre_.dR_dbg;
    J.block<3, 3>(3, 0) = -pre_.dv_dbg;
    J.block<3, 3>(3, 3) = -pre_.dv_dba;
    J.block<3, 3>(6, 0) = -pre_.dp_dbg;
    J.block<3, 3>(6, 3) = -pre_.dp_dba;
    Eigen::Map<Matrix96>{jacobians[2]} = sqrt_information_ * J;
  }
  if (jacobians[3]) {
    Matrix96 J = Matrix96::Zero();
    J.block<3, 3>(0, 0) = Jr_inv;
    J.block<3, 3>(6, 3) = RiT * Rj;
    liftPoseJacobian<9>(xj, Matrix96(sqrt_information_ * J), jacobians[3]);
  }
  if (jacobians[4]) {
    Matrix93 J = Matrix93::Zero();
    J.block<3, 3>(3, 0) = RiT;
    Eigen::Map<Matrix93>{jacobians[4]} = sqrt_information_ * J;
  }
  return true;
}

ImuPreintegrationFactor::ImuPreintegrationFactor(const std::vector<Key>& keys,
                                                 std::shared_ptr<ImuPreintegrator> preintegrator)
    : preintegrator_(std::move(preintegrator)) {
  setKeys(keys, 5);
  if (!preintegrator_ || preintegrator_->measurementCount() == 0) {
    throw Error("imu_preintegration factor", "", "the preintegrator holds no measurements");
  }
}

std::unique_ptr<ceres::CostFunction> ImuPreintegrationFactor::costFunction() const {
  return std::unique_ptr<ceres::CostFunction>(ImuPreintegrationCost::Create(preintegrator_->result()));
}

void ImuPreintegrationFactor::configure(const std::vector<Key>& keys, const ConfigNode& params,
                                        const FactorContext& context) {
  setKeys(keys, 5);
  ImuNoise noise;
  if (params.has("noise")) {
    const ConfigNode n = params.child("noise");
    noise.gyro_noise_density = factor_config::sigma(n, "gyro_noise_density");
    noise.accel_noise_density = factor_config::sigma(n, "accel_noise_density");
  } else if (context.rig) {
    noise = context.rig->imu;
  } else {
    params.fail("noise", "required when no rig is given");
  }
  const double gravity = params.getInRange<double>("gravity", 9.81, 0.0, 100.0);
  ImuBias bias;
  if (params.has("bias")) {
    const ConfigNode b = params.child("bias");
    bias.gyro = factor_config::vector<3>(b, "gyro");
    bias.accel = factor_config::vector<3>(b, "accel");
  }
  std::vector<ImuSample> samples;
  for (const auto& row : params.get<std::vector<std::vector<double>>>("samples")) {
    if (row.size() != 7) params.fail("samples", "each sample is [t, wx, wy, wz, ax, ay, az]");
    requireFinite(row.data(), 7, "samples");
    samples.push_back({row[0], Eigen::Vector3d(row[1], row[2], row[3]), Eigen::Vector3d(row[4], row[5], row[6])});
  }
  if (samples.size() < 2) params.fail("samples", "at least two samples are needed");
  const double t0 = params.get<double>("t0", samples.front().t);
  const double t1 = params.get<double>("t1", samples.back().t);
  preintegrator_ = std::make_shared<ImuPreintegrator>(PreintegrationParams::fromNoise(noise, gravity), bias);
  preintegrator_->integrateSamples(samples, t0, t1);
}

bool ImuPreintegrationFactor::reintegrateIfNeeded(const ImuBias& bias, double threshold) {
  if (preintegrator_->biasChange(bias) <= threshold) return false;
  preintegrator_->reintegrate(bias);
  return true;
}

MVP_REGISTER_FACTOR(ImuPreintegrationFactor, "imu_preintegration");

}  // namespace mvp
