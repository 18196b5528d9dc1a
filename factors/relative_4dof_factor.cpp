#include "factors/relative_4dof_factor.hpp"

#include <ceres/autodiff_cost_function.h>

#include "factors/config_reading.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp {
namespace {

struct Relative4DofResidual {
  template <typename T>
  bool operator()(const T* xi, const T* xj, T* residual) const {
    const T yaw_i = jet::yaw(jet::quaternion(xi));
    const T yaw_j = jet::yaw(jet::quaternion(xj));
    residual[0] = jet::wrap(yaw_j - yaw_i - T(dyaw)) / T(sigma_yaw);
    const jet::Vector3<T> t_ij =
        jet::yawRotation(yaw_i).transpose() * (jet::translation(xj) - jet::translation(xi));
    for (int k = 0; k < 3; ++k) residual[1 + k] = (t_ij[k] - T(dt[k])) / T(sigma_translation);
    return true;
  }
  double dyaw;
  Eigen::Vector3d dt;
  double sigma_yaw;
  double sigma_translation;
};

}  // namespace

Relative4DofFactor::Relative4DofFactor(Key pose_i, Key pose_j, const Pose4Dof& relative, double sigma_yaw,
                                       double sigma_translation)
    : relative_(relative), sigma_yaw_(sigma_yaw), sigma_translation_(sigma_translation) {
  setKeys({pose_i, pose_j}, 2);
  check();
}

Pose4Dof Relative4DofFactor::relativeOf(const SE3& T_world_i, const SE3& T_world_j) {
  const double yaw_i = yawOf(T_world_i.quaternion());
  const double yaw_j = yawOf(T_world_j.quaternion());
  return Pose4Dof{wrapAngle(yaw_j - yaw_i),
                  rotationFromYaw(yaw_i).transpose() * (T_world_j.translation() - T_world_i.translation())};
}

void Relative4DofFactor::check() const {
  const double values[6] = {relative_.yaw, relative_.t.x(), relative_.t.y(), relative_.t.z(), sigma_yaw_,
                            sigma_translation_};
  requireFinite(values, 6, "measurement");
  if (!(sigma_yaw_ > 0.0 && sigma_translation_ > 0.0)) {
    throw Error("relative_4dof factor", "sigmas", "sigmas must be positive");
  }
}

std::unique_ptr<ceres::CostFunction> Relative4DofFactor::costFunction() const {
  return std::make_unique<ceres::AutoDiffCostFunction<Relative4DofResidual, 4, 7, 7>>(
      new Relative4DofResidual{relative_.yaw, relative_.t, sigma_yaw_, sigma_translation_});
}

void Relative4DofFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 2);
  relative_.yaw = params.get<double>("yaw");
  relative_.t = factor_config::vector<3>(params, "t");
  sigma_yaw_ = params.get<double>("sigma_yaw");
  sigma_translation_ = params.get<double>("sigma_translation");
  check();
}

MVP_REGISTER_FACTOR(Relative4DofFactor, "relative_4dof");

}  // namespace mvp
