#include "factors/plane_alignment_factor.hpp"

#include <ceres/sized_cost_function.h>

#include "core/geometry/pose4dof.hpp"

namespace mvp {
namespace {

// Linear in both planes (up to the wrap), so its Jacobians are constant.
class PlaneAlignmentCost final : public ceres::SizedCostFunction<2, 2, 2> {
 public:
  PlaneAlignmentCost(double sigma_angle, double sigma_distance)
      : inv_angle_(1.0 / sigma_angle), inv_distance_(1.0 / sigma_distance) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* wall = parameters[0];
    const double* face = parameters[1];
    residuals[0] = inv_angle_ * wrapAngle(wall[0] - face[0]);
    residuals[1] = inv_distance_ * (wall[1] - face[1]);
    if (!jacobians) return true;
    for (int block = 0; block < 2; ++block) {
      if (!jacobians[block]) continue;
      const double sign = block == 0 ? 1.0 : -1.0;
      double* J = jacobians[block];
      J[0] = sign * inv_angle_;
      J[1] = 0.0;
      J[2] = 0.0;
      J[3] = sign * inv_distance_;
    }
    return true;
  }

 private:
  double inv_angle_;
  double inv_distance_;
};

}  // namespace

PlaneAlignmentFactor::PlaneAlignmentFactor(Key wall, Key plan_face, double sigma_angle, double sigma_distance)
    : sigma_angle_(sigma_angle), sigma_distance_(sigma_distance) {
  setKeys({wall, plan_face}, 2);
  check();
}

void PlaneAlignmentFactor::check() const {
  const double sigmas[2] = {sigma_angle_, sigma_distance_};
  requireFinite(sigmas, 2, "sigmas");
  if (!(sigma_angle_ > 0.0 && sigma_distance_ > 0.0)) {
    throw Error("plane_alignment factor", "sigmas", "sigmas must be positive");
  }
}

std::unique_ptr<ceres::CostFunction> PlaneAlignmentFactor::costFunction() const {
  return std::make_unique<PlaneAlignmentCost>(sigma_angle_, sigma_distance_);
}

void PlaneAlignmentFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 2);
  sigma_angle_ = params.get<double>("sigma_angle", 1e-3);
  sigma_distance_ = params.get<double>("sigma_distance", 1e-3);
  check();
}

MVP_REGISTER_FACTOR(PlaneAlignmentFactor, "plane_alignment");

}  // namespace mvp
