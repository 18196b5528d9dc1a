#include "core/variables/vertical_plane.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"

namespace mvp {

Eigen::Vector3d VerticalPlane::normal() const {
  return Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0);
}

VerticalPlane VerticalPlane::throughPoint(const Eigen::Vector3d& normal, const Eigen::Vector3d& point) {
  if (!(normal.head<2>().norm() > 1e-9)) {
    throw Error("vertical plane", "", "the normal has no horizontal component");
  }
  VerticalPlane plane;
  plane.azimuth = std::atan2(normal.y(), normal.x());
  plane.distance = plane.normal().dot(point);
  return plane;
}

bool VerticalPlaneManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  x_plus_delta[0] = wrapAngle(x[0] + delta[0]);
  x_plus_delta[1] = x[1] + delta[1];
  return true;
}

bool VerticalPlaneManifold::PlusJacobian(const double* /*x*/, double* jacobian) const {
  Eigen::Map<Eigen::Matrix2d>(jacobian).setIdentity();
  return true;
}

bool VerticalPlaneManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  y_minus_x[0] = wrapAngle(y[0] - x[0]);
  y_minus_x[1] = y[1] - x[1];
  return true;
}

bool VerticalPlaneManifold::MinusJacobian(const double* /*x*/, double* jacobian) const {
  Eigen::Map<Eigen::Matrix2d>(jacobian).setIdentity();
  return true;
}

}  // namespace mvp
