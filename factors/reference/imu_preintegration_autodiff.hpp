#pragma once
// Autodiff twin of ImuPreintegrationCost (same residual, same parameter blocks), kept as the reference
// the analytic Jacobians are tested and benchmarked against. Not registered: not a plugin.
#include <ceres/autodiff_cost_function.h>

#include "factors/imu_preintegration_factor.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp::reference {

struct ImuPreintegrationAutodiff {
  static ceres::CostFunction* Create(const PreintegratedImu& pre) {
    return new ceres::AutoDiffCostFunction<ImuPreintegrationAutodiff, 9, 7, 3, 6, 7, 3>(
        new ImuPreintegrationAutodiff{pre, imuSqrtInformation(pre.covariance)});
  }

  template <typename T>
  bool operator()(const T* xi, const T* vi_p, const T* bias, const T* xj, const T* vj_p, T* residual) const {
    const jet::Matrix3<T> Ri = jet::quaternion(xi).toRotationMatrix();
    const jet::Matrix3<T> Rj = jet::quaternion(xj).toRotationMatrix();
    const Eigen::Map<const jet::Vector3<T>> vi(vi_p), vj(vj_p), bg(bias), ba(bias + 3);
    const jet::Vector3<T> dbg = bg - pre.linearization_bias.gyro.cast<T>();
    const jet::Vector3<T> dba = ba - pre.linearization_bias.accel.cast<T>();
    const jet::Matrix3<T> dR = pre.dR.cast<T>() * jet::exp<T>(pre.dR_dbg.cast<T>() * dbg);
    const jet::Vector3<T> dv = pre.dv.cast<T>() + pre.dv_dbg.cast<T>() * dbg + pre.dv_dba.cast<T>() * dba;
    const jet::Vector3<T> dp = pre.dp.cast<T>() + pre.dp_dbg.cast<T>() * dbg + pre.dp_dba.cast<T>() * dba;
    const jet::Vector3<T> g = pre.gravity.cast<T>();
    const T dt(pre.dt);
    Eigen::Matrix<T, 9, 1> r;
    r.template head<3>() = jet::log<T>(jet::Matrix3<T>(dR.transpose() * Ri.transpose() * Rj));
    r.template segment<3>(3) = Ri.transpose() * (vj - vi - g * dt) - dv;
    r.template tail<3>() =
        Ri.transpose() * (jet::translation(xj) - jet::translation(xi) - vi * dt - T(0.5) * g * dt * dt) - dp;
    Eigen::Map<Eigen::Matrix<T, 9, 1>>{residual} = sqrt_information.cast<T>() * r;
    return true;
  }

  PreintegratedImu pre;
  Eigen::Matrix<double, 9, 9> sqrt_information;
};

}  // namespace mvp::reference
