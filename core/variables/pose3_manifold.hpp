#pragma once
// SE3 pose stored as [qx qy qz qw tx ty tz] (Eigen's quaternion order, then translation), moved on the
// right: q' = q * Exp(phi), t' = t + R rho, tangent [phi; rho]. To first order this is T * exp(xi) of
// se3.hpp, and it needs no SE3 V-matrix, which keeps Plus and the analytic factors cheap.
#include <ceres/manifold.h>

#include <Eigen/Core>

#include "core/geometry/se3.hpp"

namespace mvp {

inline constexpr int kPoseAmbientSize = 7;

class Pose3Manifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return kPoseAmbientSize; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

// Pose storage <-> SE3.
SE3 poseFromStorage(const double* x);
void poseToStorage(const SE3& pose, double* x);

// Analytic factors derive their residuals with respect to the tangent [phi; rho]; Ceres wants them with
// respect to the 7 stored numbers. This writes the ambient Jacobian whose product with the manifold's
// PlusJacobian is exactly `tangent` (the quaternion block uses that PlusJacobian's columns are orthogonal
// with norm 1/2, the translation block that R is orthonormal), for this manifold and for the 4-DoF one,
// whose moves stay on the same unit-quaternion x R3 space.
template <int Rows>
void liftPoseJacobian(const double* x, const Eigen::Matrix<double, Rows, 6, Eigen::RowMajor>& tangent,
                      double* ambient) {
  const double qx = x[0], qy = x[1], qz = x[2], qw = x[3];
  // 4 * (dq/dphi)^T = 2 [w I - [v]x, -v], a 3x4 block (columns x, y, z, w).
  Eigen::Matrix<double, 3, 4> lift_q;
  lift_q << qw, qz, -qy, -qx,
            -qz, qw, qx, -qy,
            qy, -qx, qw, -qz;
  lift_q *= 2.0;
  const Eigen::Matrix3d R = Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix();
  Eigen::Map<Eigen::Matrix<double, Rows, kPoseAmbientSize, Eigen::RowMajor>> J(ambient);
  J.template leftCols<4>().noalias() = tangent.template leftCols<3>() * lift_q;
  J.template rightCols<3>().noalias() = tangent.template rightCols<3>() * R.transpose();
}

}  // namespace mvp
