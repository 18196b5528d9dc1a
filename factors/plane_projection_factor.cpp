#include "factors/plane_projection_factor.hpp"

#include <ceres/autodiff_cost_function.h>

#include "factors/config_reading.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp {
namespace {

struct PlaneProjectionResidual {
  template <typename T>
  bool operator()(const T* x, const T* wall, T* residual) const {
    using std::atan2;
    const jet::Vector3<T> n_world = jet::quaternion(x) * normal_body.cast<T>();
    const T d_world = T(distance_body) + n_world.dot(jet::translation(x));
    residual[0] = jet::wrap(atan2(n_world.y(), n_world.x()) - wall[0]) / T(sigma_angle);
    residual[1] = (d_world - wall[1]) / T(sigma_distance);
    return true;
  }
  Eigen::Vector3d normal_body;
  double distance_body;
  double sigma_angle;
  double sigma_distance;
};

}  // namespace

PlaneProjectionFactor::PlaneProjectionFactor(Key pose, Key wall, const Eigen::Vector3d& normal_body,
                                             double distance_body, double sigma_angle, double sigma_distance)
    : normal_(normal_body), distance_(distance_body), sigma_angle_(sigma_angle), sigma_distance_(sigma_distance) {
  setKeys({pose, wall}, 2);
  check();
}

void PlaneProjectionFactor::check() {
  requireFinite(normal_.data(), 3, "normal");
  const double values[3] = {distance_, sigma_angle_, sigma_distance_};
  requireFinite(values, 3, "distance/sigmas");
  if (!(normal_.norm() > 1e-9)) throw Error("plane_projection factor", "normal", "normal is zero");
  if (!(sigma_angle_ > 0.0 && sigma_distance_ > 0.0)) {
    throw Error("plane_projection factor", "sigmas", "sigmas must be positive");
  }
  normal_.normalize();
}

std::unique_ptr<ceres::CostFunction> PlaneProjectionFactor::costFunction() const {
  return std::make_unique<ceres::AutoDiffCostFunction<PlaneProjectionResidual, 2, 7, 2>>(
      new PlaneProjectionResidual{normal_, distance_, sigma_angle_, sigma_distance_});
}

void PlaneProjectionFactor::configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) {
  setKeys(keys, 2);
  normal_ = factor_config::vector<3>(params, "normal");
  distance_ = params.get<double>("distance");
  sigma_angle_ = params.get<double>("sigma_angle", 0.02);
  sigma_distance_ = params.get<double>("sigma_distance", 0.05);
  check();
}

MVP_REGISTER_FACTOR(PlaneProjectionFactor, "plane_projection");

}  // namespace mvp
