#pragma once
// A vertical wall plane in a z-up frame: the points p with n(azimuth) . p = distance, where
// n = (cos azimuth, sin azimuth, 0) is the wall's normal. Stored as [azimuth, distance]; the azimuth is
// moved and compared on the circle, so walls facing near +-pi do not jump.
#include <ceres/manifold.h>

#include <Eigen/Core>

#include "core/geometry/se3.hpp"

namespace mvp {

struct VerticalPlane {
  double azimuth = 0.0;
  double distance = 0.0;

  Eigen::Vector3d normal() const;
  // The plane through `point` with the horizontal part of `normal` (which must not be vertical).
  static VerticalPlane throughPoint(const Eigen::Vector3d& normal, const Eigen::Vector3d& point);
  double signedDistance(const Eigen::Vector3d& point) const { return normal().dot(point) - distance; }
};

class VerticalPlaneManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 2; }
  int TangentSize() const override { return 2; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace mvp
