#include "factors/bias_random_walk_factor.hpp"

#include <ceres/sized_cost_function.h>

#include <cmath>

namespace mvp {
namespace {

class BiasRandomWalkCost final : public ceres::SizedCostFunction<6, 6, 6> {
 public:
  BiasRandomWalkCost(double inv_sigma_gyro, double inv_sigma_accel) {
    for (int k = 0; k < 3; ++k) {
      weights_[k] = inv_sigma_gyro;
      weights_[3 + k] = inv_sigma_accel;
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    for (int k = 0; k < 6; ++k) residuals[k] = weights_[k] * (parameters[1][k] - parameters[0][k]);
    if (!jacobians) return true;
    for (int block = 0; block < 2; ++block) {
      if (!jacobians[block]) continue;
      const double sign = block == 0 ? -1.0 : 1.0;
      std::fill(jacobians[block], jacobians[block] + 36, 0.0);
      for (int k = 0; k < 6; ++k) jacobians[block][k * 6 + k] = sign * weights_[k];
    }
    return true;
  }

 private:
  double weights_[6];
};

}  // namespace

BiasRandomWalkFactor::BiasRandomWalkFactor(Key bias_i, Key bias_j, double dt, double gyro_random_walk,
                                           double accel_random_walk)
    : dt_(dt), gyro_random_walk_(gyro_random_walk), accel_random_walk_(accel_random_walk) {
  setKeys({bias_i, bias_j}, 2);
  check();
}

void BiasRandomWalkFactor::check() const {
  const double values[3] = {dt_, gyro_random_walk_, accel_random_walk_};
  requireFinite(values, 3, "dt/random walks");
  if (!(dt_ > 0.0 && gyro_random_walk_ > 0.0 && accel_random_walk_ > 0.0)) {
    throw Error("bias_random_walk factor", "", "dt and the random walks must be positive");
  }
}

std::unique_ptr<ceres::CostFunction> BiasRandomWalkFactor::costFunction() const {
  const double root_dt = std::sqrt(dt_);
  return std::make_unique<BiasRandomWalkCost>(1.0 / (gyro_random_walk_ * root_dt),
                                              1.0 / (accel_random_walk_ * root_dt));
}

void BiasRandomWalkFactor::configure(const std::vector<Key>& keys, const ConfigNode& params,
                                     const FactorContext& context) {
  setKeys(keys, 2);
  dt_ = params.get<double>("dt");
  if (params.has("gyro_random_walk") || !context.rig) {
    gyro_random_walk_ = params.get<double>("gyro_random_walk");
    accel_random_walk_ = params.get<double>("accel_random_walk");
  } else {
    gyro_random_walk_ = context.rig->imu.gyro_random_walk;
    accel_random_walk_ = context.rig->imu.accel_random_walk;
  }
  check();
}

MVP_REGISTER_FACTOR(BiasRandomWalkFactor, "bias_random_walk");

}  // namespace mvp
