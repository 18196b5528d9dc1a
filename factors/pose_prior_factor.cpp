#include "factors/pose_prior_factor.hpp"

#include <ceres/autodiff_cost_function.h>

#include "factors/config_reading.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp {
namespace {

struct PosePriorResidual {
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    const Eigen::Quaternion<T> q_inverse_target = target_q.conjugate().cast<T>();
    const jet::Vector3<T> dphi = jet::log(Eigen::Quaternion<T>(q_inverse_target * jet::quaternion(x)));
    const jet::Vector3<T> drho = q_inverse_target * (jet::translation(x) - target_t.cast<T>());
    for (int i = 0; i < 3; ++i) {
      residual[i] = dphi[i] / T(sigma_rotation);
      residual[3 + i] = drho[i] / T(sigma_translation);
    }
    return true;
  }
  Eigen::Quaterniond target_q;
  Eigen::Vector3d target_t;
  double sigma_rotation;
  double sigma_translation;
};

}  // namespace

PosePriorFactor::PosePriorFactor(Key pose, const SE3& target, double sigma_rotation, double sigma_translation)
    : target_(target), sigma_rotation_(sigma_rotation), sigma_translation_(sigma_translation) {
  setKeys({pose}, 1);
  check();
}

void PosePriorFactor::check() const {
  requireFinite(target_.translation().data(), 3, "target.t");
  requireFinite(target_.quaternion().coeffs().data(), 4, "target.q");
  const double sigmas[2] = {sigma_rotation_, sigma_translation_};
  requireFinite(sigmas, 2, "sigmas");
  if (!(sigma_rotation_ > 0.0 && sigma_translation_ > 0.0)) {
    throw Error("pose_prior factor", "sigmas", "sigmas must be positive");
  }
}

std::unique_ptr<ceres::CostFunction> PosePriorFactor::costFunction() const {
  return std::make_unique<ceres::AutoDiffCostFunction<PosePriorResidual, 6, 7>>(new PosePriorResidual{
      target_.quaternion(), target_.translation(), sigma_rotation_, sigma_translation_});
}

void PosePriorFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 1);
  target_ = factor_config::pose(params, "target");
  sigma_rotation_ = params.get<double>("sigma_rotation");
  sigma_translation_ = params.get<double>("sigma_translation");
  check();
}

MVP_REGISTER_FACTOR(PosePriorFactor, "pose_prior");

}  // namespace mvp
