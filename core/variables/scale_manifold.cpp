#include "core/variables/scale_manifold.hpp"

#include <cmath>

namespace mvp {

bool ScaleManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  x_plus_delta[0] = x[0] * std::exp(delta[0]);
  return true;
}

bool ScaleManifold::PlusJacobian(const double* x, double* jacobian) const {
  jacobian[0] = x[0];
  return true;
}

bool ScaleManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  if (!(x[0] > 0.0) || !(y[0] > 0.0)) return false;
  y_minus_x[0] = std::log(y[0] / x[0]);
  return true;
}

bool ScaleManifold::MinusJacobian(const double* x, double* jacobian) const {
  jacobian[0] = 1.0 / x[0];
  return true;
}

}  // namespace mvp
