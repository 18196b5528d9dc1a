#include "factors/imu_gravity_scale_factor.hpp"

#include <ceres/autodiff_cost_function.h>

#include "factors/imu_preintegration_factor.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp {
namespace {

struct ImuGravityScaleResidual {
  template <typename T>
  bool operator()(const T* xi, const T* vi_p, const T* xj, const T* vj_p, const T* bias, const T* gravity_dir,
                  const T* scale, T* residual) const {
    const jet::Matrix3<T> Ri = jet::quaternion(xi).toRotationMatrix();
    const jet::Matrix3<T> Rj = jet::quaternion(xj).toRotationMatrix();
    const Eigen::Map<const jet::Vector3<T>> vi(vi_p), vj(vj_p), bg(bias), ba(bias + 3), dir(gravity_dir);
    const jet::Vector3<T> dbg = bg - pre.linearization_bias.gyro.cast<T>();
    const jet::Vector3<T> dba = ba - pre.linearization_bias.accel.cast<T>();
    const jet::Matrix3<T> dR = pre.dR.cast<T>() * jet::exp<T>(pre.dR_dbg.cast<T>() * dbg);
    const jet::Vector3<T> dv = pre.dv.cast<T>() + pre.dv_dbg.cast<T>() * dbg + pre.dv_dba.cast<T>() * dba;
    const jet::Vector3<T> dp = pre.dp.cast<T>() + pre.dp_dbg.cast<T>() * dbg + pre.dp_dba.cast<T>() * dba;
    const jet::Vector3<T> g = T(gravity_magnitude) * dir;
    const T dt(pre.dt);

    Eigen::Matrix<T, 9, 1> r;
    r.template head<3>() = jet::log<T>(jet::Matrix3<T>(dR.transpose() * Ri.transpose() * Rj));
    r.template segment<3>(3) = Ri.transpose() * (vj - vi - g * dt) - dv;
    r.template tail<3>() =
        Ri.transpose() * (scale[0] * (jet::translation(xj) - jet::translation(xi)) - vi * dt - T(0.5) * g * dt * dt) - dp;
    Eigen::Map<Eigen::Matrix<T, 9, 1>>{residual} = sqrt_information.cast<T>() * r;
    return true;
  }
  PreintegratedImu pre;
  Eigen::Matrix<double, 9, 9> sqrt_information;
  double gravity_magnitude;
};

}  // namespace

ImuGravityScaleFactor::ImuGravityScaleFactor(const std::vector<Key>& keys,
                                             std::shared_ptr<const ImuPreintegrator> preintegrator,
                                             double gravity_magnitude)
    : preintegrator_(std::move(preintegrator)), gravity_magnitude_(gravity_magnitude) {
  setKeys(keys, 7);
  if (!preintegrator_ || preintegrator_->measurementCount() == 0) {
    throw Error("imu_gravity_scale factor", "", "the preintegrator holds no measurements");
  }
  requireFinite(&gravity_magnitude_, 1, "gravity");
}

std::unique_ptr<ceres::CostFunction> ImuGravityScaleFactor::costFunction() const {
  const PreintegratedImu& pre = preintegrator_->result();
  return std::make_unique<ceres::AutoDiffCostFunction<ImuGravityScaleResidual, 9, 7, 3, 7, 3, 6, 3, 1>>(
      new ImuGravityScaleResidual{pre, imuSqrtInformation(pre.covariance), gravity_magnitude_});
}

void ImuGravityScaleFactor::configure(const std::vector<Key>& keys, const ConfigNode& params,
                                      const FactorContext& context) {
  setKeys(keys, 7);
  // Same measurement block as the imu_preintegration factor (whose keys are i's state, a bias and j's
  // state); read it through that plugin.
  const std::vector<Key> imu_keys = {keys[0], keys[1], keys[4], keys[2], keys[3]};
  ImuPreintegrationFactor reader;
  reader.configure(imu_keys, params, context);
  preintegrator_ = std::make_shared<ImuPreintegrator>(reader.preintegrator());
  gravity_magnitude_ = reader.preintegrator().params().gravity.norm();
}

MVP_REGISTER_FACTOR(ImuGravityScaleFactor, "imu_gravity_scale");

}  // namespace mvp
