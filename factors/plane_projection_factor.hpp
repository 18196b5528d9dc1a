#pragma once
// `plane_projection`: wall W(k) (vertical plane in the world) observed from keyframe X(i). The
// measurement is the wall as fitted in the keyframe's own frame when it observed it (unit normal n_b,
// distance d_b: n_b . p_b = d_b), so the edge holds the local observation, not a drifted global one
// (paper Sec. III-D Step 1). The observation is carried to the world with the current pose,
//   n_w = R n_b,  d_w = d_b + n_w . t,
// and compared with the wall: [wrap(azimuth(n_w) - azimuth) / sigma_angle; (offset_w - offset) / sigma_distance],
// a plane's offset being its distance from the reference point `at` (the detected wall's centre; the
// origin by default), d - n . at, as the plane_alignment edge takes it.
#include <Eigen/Core>

#include "factors/factor.hpp"

namespace mvp {

class PlaneProjectionFactor final : public Factor {
 public:
  PlaneProjectionFactor() = default;
  PlaneProjectionFactor(Key pose, Key wall, const Eigen::Vector3d& normal_body, double distance_body,
                        double sigma_angle, double sigma_distance, const Eigen::Vector2d& at = Eigen::Vector2d::Zero());

  std::string type() const override { return "plane_projection"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: normal [nx, ny, nz] and distance in the keyframe frame, sigma_angle (rad), sigma_distance (m),
  // at_x, at_y (m, default 0): the reference point.
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check();
  Eigen::Vector3d normal_ = Eigen::Vector3d::UnitX();
  double distance_ = 0.0;
  double sigma_angle_ = 1.0;
  double sigma_distance_ = 1.0;
  Eigen::Vector2d at_ = Eigen::Vector2d::Zero();
};

}  // namespace mvp
