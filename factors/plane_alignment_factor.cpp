#include "factors/plane_alignment_factor.hpp"

#include <ceres/sized_cost_function.h>

#include <cmath>

#include "core/geometry/pose4dof.hpp"

namespace mvp {
namespace {

// The distance mismatch is taken at the reference point `at` (the detected wall's centre): a plane's
// distance from the point, d - n(az) . at. At the origin of a plan whose walls lie 30 m away, a degree
// of azimuth would move the plane 0.5 m at the wall while leaving d matched.
class PlaneAlignmentCost final : public ceres::SizedCostFunction<2, 2, 2> {
 public:
  PlaneAlignmentCost(double sigma_angle, double sigma_distance, const Eigen::Vector2d& at)
      : inv_angle_(1.0 / sigma_angle), inv_distance_(1.0 / sigma_distance), at_(at) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* wall = parameters[0];
    const double* face = parameters[1];
    const auto offset = [&](const double* plane) { return plane[1] - std::cos(plane[0]) * at_.x() - std::sin(plane[0]) * at_.y(); };
    residuals[0] = inv_angle_ * wrapAngle(wall[0] - face[0]);
    residuals[1] = inv_distance_ * (offset(wall) - offset(face));
    if (!jacobians) return true;
    for (int block = 0; block < 2; ++block) {
      if (!jacobians[block]) continue;
      const double sign = block == 0 ? 1.0 : -1.0;
      const double az = parameters[block][0];
      double* J = jacobians[block];
      J[0] = sign * inv_angle_;
      J[1] = 0.0;
      J[2] = sign * inv_distance_ * (std::sin(az) * at_.x() - std::cos(az) * at_.y());
      J[3] = sign * inv_distance_;
    }
    return true;
  }

 private:
  double inv_angle_;
  double inv_distance_;
  Eigen::Vector2d at_;
};

}  // namespace

PlaneAlignmentFactor::PlaneAlignmentFactor(Key wall, Key plan_face, double sigma_angle, double sigma_distance,
                                           const Eigen::Vector2d& at)
    : sigma_angle_(sigma_angle), sigma_distance_(sigma_distance), at_(at) {
  setKeys({wall, plan_face}, 2);
  check();
}

void PlaneAlignmentFactor::check() const {
  const double sigmas[2] = {sigma_angle_, sigma_distance_};
  requireFinite(sigmas, 2, "sigmas");
  requireFinite(at_.data(), 2, "at");
  if (!(sigma_angle_ > 0.0 && sigma_distance_ > 0.0)) {
    throw Error("plane_alignment factor", "sigmas", "sigmas must be positive");
  }
}

std::unique_ptr<ceres::CostFunction> PlaneAlignmentFactor::costFunction() const {
  return std::make_unique<PlaneAlignmentCost>(sigma_angle_, sigma_distance_, at_);
}

void PlaneAlignmentFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 2);
  sigma_angle_ = params.get<double>("sigma_angle", 1e-3);
  sigma_distance_ = params.get<double>("sigma_distance", 1e-3);
  at_ = Eigen::Vector2d(params.get<double>("at_x", 0.0), params.get<double>("at_y", 0.0));
  check();
}

MVP_REGISTER_FACTOR(PlaneAlignmentFactor, "plane_alignment");

}  // namespace mvp
