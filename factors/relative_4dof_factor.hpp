#pragma once
// `relative_4dof`: yaw and translation of X(j) relative to X(i), the covisibility and temporal edges of
// the pose graphs. With yaw_i, yaw_j the poses' yaws, the residual is
//   [wrap(yaw_j - yaw_i - dyaw) / sigma_yaw;  (Rz(yaw_i)^T (t_j - t_i) - dt) / sigma_translation]
// so it is invariant to a common yaw turn and shift of both poses (the 4 unobservable directions).
#include "core/geometry/pose4dof.hpp"
#include "factors/factor.hpp"

namespace mvp {

class Relative4DofFactor final : public Factor {
 public:
  Relative4DofFactor() = default;
  // `relative`: dyaw and dt (in the yaw-only frame of i).
  Relative4DofFactor(Key pose_i, Key pose_j, const Pose4Dof& relative, double sigma_yaw, double sigma_translation);
  // The relative measurement that two poses have now (what the SLAM estimate says before a correction).
  static Pose4Dof relativeOf(const SE3& T_world_i, const SE3& T_world_j);

  std::string type() const override { return "relative_4dof"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: yaw (rad), t [x, y, z], sigma_yaw, sigma_translation.
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check() const;
  Pose4Dof relative_;
  double sigma_yaw_ = 1.0;
  double sigma_translation_ = 1.0;
};

}  // namespace mvp
