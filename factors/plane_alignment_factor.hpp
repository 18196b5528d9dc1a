#pragma once
// `plane_alignment`: the pi_s (-) pi_plan edge of the plan mini-graph between a detected wall W(k) and
// its matched plan face F(m) (normally fixed): azimuth and signed-distance mismatch,
//   [wrap(azimuth_s - azimuth_plan) / sigma_angle; (offset_s - offset_plan) / sigma_distance],
// a plane's offset being its distance from the reference point `at` (the detected wall's centre; the
// origin by default): d - n(azimuth) . at.
// Both planes carry their normals with the same orientation, so a face seen from its back is penalized.
#include <Eigen/Core>

#include "factors/factor.hpp"

namespace mvp {

class PlaneAlignmentFactor final : public Factor {
 public:
  PlaneAlignmentFactor() = default;
  PlaneAlignmentFactor(Key wall, Key plan_face, double sigma_angle, double sigma_distance,
                       const Eigen::Vector2d& at = Eigen::Vector2d::Zero());

  std::string type() const override { return "plane_alignment"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: sigma_angle (rad, default 1e-3), sigma_distance (m, default 1e-3): a high-information edge;
  // at_x, at_y (m, default 0): the reference point.
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check() const;
  double sigma_angle_ = 1e-3;
  double sigma_distance_ = 1e-3;
  Eigen::Vector2d at_ = Eigen::Vector2d::Zero();
};

}  // namespace mvp
