#pragma once
// `bias_prior`: a prior on an IMU bias B(k), [(bg - bg_prior) / sigma_gyro; (ba - ba_prior) / sigma_accel].
// The inertial-only initialization needs it: over a few seconds the accelerometer bias and the gravity
// direction are nearly interchangeable, and the prior says the bias is small.
#include "core/imu_strapdown.hpp"
#include "factors/factor.hpp"

namespace mvp {

class BiasPriorFactor final : public Factor {
 public:
  BiasPriorFactor() = default;
  BiasPriorFactor(Key bias, const ImuBias& prior, double sigma_gyro, double sigma_accel);

  std::string type() const override { return "bias_prior"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: optional prior {gyro: [3], accel: [3]} (default zero), sigma_gyro (rad/s), sigma_accel (m/s^2).
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check() const;
  ImuBias prior_;
  double sigma_gyro_ = 1.0;
  double sigma_accel_ = 1.0;
};

}  // namespace mvp
