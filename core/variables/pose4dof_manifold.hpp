#pragma once
// The pose storage of pose3_manifold.hpp moved in yaw and translation only: q' = Rz(dyaw) * q,
// t' = t + dt (both in the world frame), tangent [dyaw; dt]. Roll and pitch are observable with gravity
// and stay as they are; pose graphs (mini-graph, propagation, essential graph) use this manifold.
#include <ceres/manifold.h>

namespace mvp {

class Pose4DofManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 4; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  // Yaw difference (swing-twist yaw of pose4dof.hpp) and translation difference; exact when y and x
  // share their tilt, which Plus preserves.
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace mvp
