#pragma once
// `imu_preintegration`: the preintegrated IMU increments between keyframes i and j as a 9-dimensional
// residual [r_R, r_v, r_p] (Forster et al. 2017, Eq. 45) on X(i), V(i), B(i), X(j), V(j), with analytic
// Jacobians and the bias entering through the first-order correction. The bias of j is tied to that of
// i by a separate bias_random_walk factor.
#include <ceres/sized_cost_function.h>

#include <memory>

#include "factors/factor.hpp"
#include "factors/imu_preintegrator.hpp"

namespace mvp {

// Parameter blocks: pose i (7), velocity i (3), bias i (6), pose j (7), velocity j (3).
class ImuPreintegrationCost final : public ceres::SizedCostFunction<9, 7, 3, 6, 7, 3> {
 public:
  static ImuPreintegrationCost* Create(const PreintegratedImu& preintegrated);
  explicit ImuPreintegrationCost(const PreintegratedImu& preintegrated);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  PreintegratedImu pre_;
  Eigen::Matrix<double, 9, 9> sqrt_information_;  // upper triangular, U^T U = covariance^-1
};

// Upper-triangular U with U^T U = covariance^-1; throws mvp::Error when not positive definite.
Eigen::Matrix<double, 9, 9> imuSqrtInformation(const Eigen::Matrix<double, 9, 9>& covariance);

class ImuPreintegrationFactor final : public Factor {
 public:
  ImuPreintegrationFactor() = default;
  // keys: X(i), V(i), B(i), X(j), V(j). The preintegrator is shared so its owner can reintegrate it.
  ImuPreintegrationFactor(const std::vector<Key>& keys, std::shared_ptr<ImuPreintegrator> preintegrator);

  std::string type() const override { return "imu_preintegration"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: samples [[t, wx, wy, wz, ax, ay, az], ...], optional t0/t1 (default the first/last sample),
  // optional linearization bias {gyro, accel}, noise densities from the rig or `noise` {gyro_noise_density,
  // accel_noise_density}, optional gravity magnitude.
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

  ImuPreintegrator& preintegrator() { return *preintegrator_; }
  const ImuPreintegrator& preintegrator() const { return *preintegrator_; }
  // Re-integrates about `bias` when it moved more than `threshold` from the linearization bias;
  // returns whether it did.
  bool reintegrateIfNeeded(const ImuBias& bias, double threshold);

 private:
  std::shared_ptr<ImuPreintegrator> preintegrator_;
};

}  // namespace mvp
