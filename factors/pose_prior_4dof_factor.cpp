#include "factors/pose_prior_4dof_factor.hpp"

#include <ceres/autodiff_cost_function.h>

#include "factors/config_reading.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp {
namespace {

struct PosePrior4DofResidual {
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    residual[0] = jet::wrap(jet::yaw(jet::quaternion(x)) - T(yaw)) / T(sigma_yaw);
    for (int i = 0; i < 3; ++i) residual[1 + i] = (x[4 + i] - T(t[i])) / T(sigma_translation);
    return true;
  }
  double yaw;
  Eigen::Vector3d t;
  double sigma_yaw;
  double sigma_translation;
};

}  // namespace

PosePrior4DofFactor::PosePrior4DofFactor(Key pose, const Pose4Dof& target, double sigma_yaw, double sigma_translation)
    : target_(target), sigma_yaw_(sigma_yaw), sigma_translation_(sigma_translation) {
  setKeys({pose}, 1);
  check();
}

void PosePrior4DofFactor::check() const {
  const double values[6] = {target_.yaw, target_.t.x(), target_.t.y(), target_.t.z(), sigma_yaw_, sigma_translation_};
  requireFinite(values, 6, "target");
  if (!(sigma_yaw_ > 0.0 && sigma_translation_ > 0.0)) {
    throw Error("pose_prior_4dof factor", "sigmas", "sigmas must be positive");
  }
}

std::unique_ptr<ceres::CostFunction> PosePrior4DofFactor::costFunction() const {
  return std::make_unique<ceres::AutoDiffCostFunction<PosePrior4DofResidual, 4, 7>>(
      new PosePrior4DofResidual{target_.yaw, target_.t, sigma_yaw_, sigma_translation_});
}

void PosePrior4DofFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 1);
  target_.yaw = params.get<double>("yaw");
  target_.t = factor_config::vector<3>(params, "t");
  sigma_yaw_ = params.get<double>("sigma_yaw");
  sigma_translation_ = params.get<double>("sigma_translation");
  check();
}

MVP_REGISTER_FACTOR(PosePrior4DofFactor, "pose_prior_4dof");

}  // namespace mvp
