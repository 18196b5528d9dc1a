#include "factors/bias_prior_factor.hpp"

#include <ceres/sized_cost_function.h>

#include <algorithm>

namespace mvp {
namespace {

class BiasPriorCost final : public ceres::SizedCostFunction<6, 6> {
 public:
  BiasPriorCost(const ImuBias& prior, double inv_sigma_gyro, double inv_sigma_accel) {
    for (int k = 0; k < 3; ++k) {
      prior_[k] = prior.gyro[k];
      prior_[3 + k] = prior.accel[k];
      weights_[k] = inv_sigma_gyro;
      weights_[3 + k] = inv_sigma_accel;
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    for (int k = 0; k < 6; ++k) residuals[k] = weights_[k] * (parameters[0][k] - prior_[k]);
    if (jacobians && jacobians[0]) {
      std::fill(jacobians[0], jacobians[0] + 36, 0.0);
      for (int k = 0; k < 6; ++k) jacobians[0][k * 6 + k] = weights_[k];
    }
    return true;
  }

 private:
  double prior_[6];
  double weights_[6];
};

}  // namespace

BiasPriorFactor::BiasPriorFactor(Key bias, const ImuBias& prior, double sigma_gyro, double sigma_accel)
    : prior_(prior), sigma_gyro_(sigma_gyro), sigma_accel_(sigma_accel) {
  setKeys({bias}, 1);
  check();
}

void BiasPriorFactor::check() const {
  requireFinite(prior_.gyro.data(), 3, "prior.gyro");
  requireFinite(prior_.accel.data(), 3, "prior.accel");
  const double sigmas[2] = {sigma_gyro_, sigma_accel_};
  requireFinite(sigmas, 2, "sigmas");
  if (!(sigma_gyro_ > 0.0 && sigma_accel_ > 0.0)) throw Error("bias_prior factor", "sigmas", "sigmas must be positive");
}

std::unique_ptr<ceres::CostFunction> BiasPriorFactor::costFunction() const {
  return std::make_unique<BiasPriorCost>(prior_, 1.0 / sigma_gyro_, 1.0 / sigma_accel_);
}

void BiasPriorFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 1);
  if (params.has("prior")) {
    const ConfigNode prior = params.child("prior");
    const auto vector3 = [&](const char* key) {
      const std::vector<double> v = prior.get<std::vector<double>>(key, {0.0, 0.0, 0.0});
      if (v.size() != 3) prior.fail(key, "needs 3 numbers");
      return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    prior_.gyro = vector3("gyro");
    prior_.accel = vector3("accel");
  }
  sigma_gyro_ = params.get<double>("sigma_gyro");
  sigma_accel_ = params.get<double>("sigma_accel");
  check();
}

MVP_REGISTER_FACTOR(BiasPriorFactor, "bias_prior");

}  // namespace mvp
