#pragma once
// `pose_prior_4dof`: prior on the yaw and translation of X(k) (roll and pitch are gravity's), residual
// [wrap(yaw - yaw_target) / sigma_yaw; (t - t_target) / sigma_translation]. The gauge prior of 4-DoF
// pose graphs.
#include "core/geometry/pose4dof.hpp"
#include "factors/factor.hpp"

namespace mvp {

class PosePrior4DofFactor final : public Factor {
 public:
  PosePrior4DofFactor() = default;
  PosePrior4DofFactor(Key pose, const Pose4Dof& target, double sigma_yaw, double sigma_translation);

  std::string type() const override { return "pose_prior_4dof"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: yaw (rad), t [x, y, z], sigma_yaw (rad), sigma_translation (m).
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check() const;
  Pose4Dof target_;
  double sigma_yaw_ = 1.0;
  double sigma_translation_ = 1.0;
};

}  // namespace mvp
