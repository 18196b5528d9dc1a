#include "factors/scale_prior_factor.hpp"

#include <ceres/sized_cost_function.h>

#include <cmath>

namespace mvp {
namespace {

class ScalePriorCost final : public ceres::SizedCostFunction<1, 1> {
 public:
  ScalePriorCost(double prior, double log_sigma) : log_prior_(std::log(prior)), inv_sigma_(1.0 / log_sigma) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double s = parameters[0][0];
    if (!(s > 0.0)) return false;
    residuals[0] = inv_sigma_ * (std::log(s) - log_prior_);
    if (jacobians && jacobians[0]) jacobians[0][0] = inv_sigma_ / s;
    return true;
  }

 private:
  double log_prior_;
  double inv_sigma_;
};

}  // namespace

ScalePriorFactor::ScalePriorFactor(Key scale, double prior, double log_sigma) : prior_(prior), log_sigma_(log_sigma) {
  setKeys({scale}, 1);
  check();
}

void ScalePriorFactor::check() const {
  const double values[2] = {prior_, log_sigma_};
  requireFinite(values, 2, "prior and log_sigma");
  if (!(prior_ > 0.0)) throw Error("scale_prior factor", "prior", "the prior scale must be positive");
  if (!(log_sigma_ > 0.0)) throw Error("scale_prior factor", "log_sigma", "log_sigma must be positive");
}

std::unique_ptr<ceres::CostFunction> ScalePriorFactor::costFunction() const {
  return std::make_unique<ScalePriorCost>(prior_, log_sigma_);
}

void ScalePriorFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 1);
  prior_ = params.get<double>("prior", 1.0);
  log_sigma_ = params.get<double>("log_sigma");
  check();
}

MVP_REGISTER_FACTOR(ScalePriorFactor, "scale_prior");

}  // namespace mvp
