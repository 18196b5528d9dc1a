#pragma once
// `scale_prior`: a prior on a map scale S(k) in log space, (log s - log s_prior) / sigma. A map seeded
// metrically from the rig's own baseline (cross-camera seeding) knows its scale roughly before the IMU
// has seen any acceleration; this lets the inertial initialization use that knowledge at rest.
#include "factors/factor.hpp"

namespace mvp {

class ScalePriorFactor final : public Factor {
 public:
  ScalePriorFactor() = default;
  ScalePriorFactor(Key scale, double prior, double log_sigma);

  std::string type() const override { return "scale_prior"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: prior (positive, default 1), log_sigma (standard deviation of log s).
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check() const;
  double prior_ = 1.0;
  double log_sigma_ = 1.0;
};

}  // namespace mvp
