#pragma once
// `pose_prior`: 6-DoF prior on X(k), residual [Log(R_target^T R); R_target^T (t - t_target)] (the pose3
// manifold's Minus), whitened by rotation and translation sigmas.
#include "core/geometry/se3.hpp"
#include "factors/factor.hpp"

namespace mvp {

class PosePriorFactor final : public Factor {
 public:
  PosePriorFactor() = default;
  PosePriorFactor(Key pose, const SE3& target, double sigma_rotation, double sigma_translation);

  std::string type() const override { return "pose_prior"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: target {q, t}, sigma_rotation (rad), sigma_translation (m).
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check() const;
  SE3 target_;
  double sigma_rotation_ = 1.0;
  double sigma_translation_ = 1.0;
};

}  // namespace mvp
