#include "core/variables/pose4dof_manifold.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/pose4dof.hpp"

namespace mvp {
namespace {

Eigen::Quaterniond quaternionOf(const double* x) { return Eigen::Quaterniond(x[3], x[0], x[1], x[2]); }

}  // namespace

bool Pose4DofManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(delta[0], Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond q = (turn * quaternionOf(x)).normalized();
  x_plus_delta[0] = q.x();
  x_plus_delta[1] = q.y();
  x_plus_delta[2] = q.z();
  x_plus_delta[3] = q.w();
  for (int i = 0; i < 3; ++i) x_plus_delta[4 + i] = x[4 + i] + delta[1 + i];
  return true;
}

bool Pose4DofManifold::PlusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 7, 4, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  // d(Rz(a) q)/da at 0 = 0.5 (e_z, 0) * q.
  const double qx = x[0], qy = x[1], qz = x[2], qw = x[3];
  J.block<4, 1>(0, 0) << -0.5 * qy, 0.5 * qx, 0.5 * qw, -0.5 * qz;
  J.block<3, 3>(4, 1).setIdentity();
  return true;
}

bool Pose4DofManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  y_minus_x[0] = wrapAngle(yawOf(quaternionOf(y)) - yawOf(quaternionOf(x)));
  for (int i = 0; i < 3; ++i) y_minus_x[1 + i] = y[4 + i] - x[4 + i];
  return true;
}

bool Pose4DofManifold::MinusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 4, 7, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  // yaw = 2 atan2(qz, qw) for the normalized quaternion.
  const double qz = x[2], qw = x[3];
  const double n = qz * qz + qw * qw;
  J(0, 2) = 2.0 * qw / n;
  J(0, 3) = -2.0 * qz / n;
  J.block<3, 3>(1, 4).setIdentity();
  return true;
}

}  // namespace mvp
