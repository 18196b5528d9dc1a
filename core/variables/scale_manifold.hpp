#pragma once
// A positive scalar (the metric scale of a visual map) moved in log space, s' = s exp(delta), so it
// can never cross zero during inertial initialization.
#include <ceres/manifold.h>

namespace mvp {

class ScaleManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 1; }
  int TangentSize() const override { return 1; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace mvp
