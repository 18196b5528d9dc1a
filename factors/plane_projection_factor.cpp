#include "factors/plane_projection_factor.hpp"

#include <ceres/autodiff_cost_function.h>

#include "factors/config_reading.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp {
namespace {

// The distance mismatch is taken at the reference point `at` (the detected wall's centre): compared at
// the origin of a plan whose walls lie 30 m away, a wall turned by 5 mrad matched its observers' distances
// there while lying 0.17 m off them at the wall (floor_1: Step 1 then left its observers 0.24 m off the
// face it had put the wall on).
struct PlaneProjectionResidual {
  template <typename T>
  bool operator()(const T* x, const T* wall, T* residual) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    const jet::Vector3<T> n_world = jet::quaternion(x) * normal_body.cast<T>();
    const T d_world = T(distance_body) + n_world.dot(jet::translation(x));
    const T offset_world = d_world - n_world.x() * T(at.x()) - n_world.y() * T(at.y());
    const T offset_wall = wall[1] - cos(wall[0]) * T(at.x()) - sin(wall[0]) * T(at.y());
    residual[0] = jet::wrap(atan2(n_world.y(), n_world.x()) - wall[0]) / T(sigma_angle);
    residual[1] = (offset_world - offset_wall) / T(sigma_distance);
    return true;
  }
  Eigen::Vector3d normal_body;
  double distance_body;
  double sigma_angle;
  double sigma_distance;
  Eigen::Vector2d at;
};

}  // namespace

PlaneProjectionFactor::PlaneProjectionFactor(Key pose, Key wall, const Eigen::Vector3d& normal_body,
                                             double distance_body, double sigma_angle, double sigma_distance,
                                             const Eigen::Vector2d& at)
    : normal_(normal_body), distance_(distance_body), sigma_angle_(sigma_angle), sigma_distance_(sigma_distance), at_(at) {
  setKeys({pose, wall}, 2);
  check();
}

void PlaneProjectionFactor::check() {
  requireFinite(normal_.data(), 3, "normal");
  const double values[5] = {distance_, sigma_angle_, sigma_distance_, at_.x(), at_.y()};
  requireFinite(values, 5, "distance/sigmas/reference point");
  if (!(normal_.norm() > 1e-9)) throw Error("plane_projection factor", "normal", "normal is zero");
  if (!(sigma_angle_ > 0.0 && sigma_distance_ > 0.0)) {
    throw Error("plane_projection factor", "sigmas", "sigmas must be positive");
  }
  normal_.normalize();
}

std::unique_ptr<ceres::CostFunction> PlaneProjectionFactor::costFunction() const {
  return std::make_unique<ceres::AutoDiffCostFunction<PlaneProjectionResidual, 2, 7, 2>>(
      new PlaneProjectionResidual{normal_, distance_, sigma_angle_, sigma_distance_, at_});
}

void PlaneProjectionFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 2);
  normal_ = factor_config::vector<3>(params, "normal");
  distance_ = params.get<double>("distance");
  sigma_angle_ = params.get<double>("sigma_angle", 0.02);
  sigma_distance_ = params.get<double>("sigma_distance", 0.05);
  at_ = {params.get<double>("at_x", 0.0), params.get<double>("at_y", 0.0)};
  check();
}

MVP_REGISTER_FACTOR(PlaneProjectionFactor, "plane_projection");

}  // namespace mvp
