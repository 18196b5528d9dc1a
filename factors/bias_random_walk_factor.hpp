#pragma once
// `bias_random_walk`: the IMU bias of keyframe j equals that of i up to the random walk over dt,
//   [(bg_j - bg_i) / (sigma_gw sqrt(dt)); (ba_j - ba_i) / (sigma_aw sqrt(dt))].
#include "factors/factor.hpp"

namespace mvp {

class BiasRandomWalkFactor final : public Factor {
 public:
  BiasRandomWalkFactor() = default;
  BiasRandomWalkFactor(Key bias_i, Key bias_j, double dt, double gyro_random_walk, double accel_random_walk);

  std::string type() const override { return "bias_random_walk"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: dt (s); gyro_random_walk and accel_random_walk, or taken from the rig's IMU.
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check() const;
  double dt_ = 0.0;
  double gyro_random_walk_ = 0.0;
  double accel_random_walk_ = 0.0;
};

}  // namespace mvp
