#include "core/variables/pose3_manifold.hpp"

#include "core/geometry/so3.hpp"

namespace mvp {
namespace {

Eigen::Quaterniond quaternionOf(const double* x) { return Eigen::Quaterniond(x[3], x[0], x[1], x[2]); }

// d(q * Exp(phi)) / d phi at phi = 0, rows x y z w: 0.5 [w I + [v]x; -v^T].
Eigen::Matrix<double, 4, 3> quaternionPlusJacobian(const double* x) {
  const double qx = x[0], qy = x[1], qz = x[2], qw = x[3];
  Eigen::Matrix<double, 4, 3> J;
  J << qw, -qz, qy,
       qz, qw, -qx,
       -qy, qx, qw,
       -qx, -qy, -qz;
  return 0.5 * J;
}

}  // namespace

SE3 poseFromStorage(const double* x) {
  return SE3(quaternionOf(x).normalized(), Eigen::Vector3d(x[4], x[5], x[6]));
}

void poseToStorage(const SE3& pose, double* x) {
  const Eigen::Quaterniond& q = pose.quaternion();
  x[0] = q.x();
  x[1] = q.y();
  x[2] = q.z();
  x[3] = q.w();
  Eigen::Map<Eigen::Vector3d>(x + 4) = pose.translation();
}

bool Pose3Manifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  const Eigen::Quaterniond q = quaternionOf(x);
  const Eigen::Map<const Eigen::Vector3d> phi(delta), rho(delta + 3), t(x + 4);
  const Eigen::Quaterniond q_new = (q * so3::expQuaternion(phi)).normalized();
  const Eigen::Vector3d t_new = t + q * rho;
  poseToStorage(SE3(q_new, t_new), x_plus_delta);
  return true;
}

bool Pose3Manifold::PlusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  J.topLeftCorner<4, 3>() = quaternionPlusJacobian(x);
  J.bottomRightCorner<3, 3>() = quaternionOf(x).toRotationMatrix();
  return true;
}

bool Pose3Manifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  const Eigen::Quaterniond qx = quaternionOf(x), qy = quaternionOf(y);
  const Eigen::Map<const Eigen::Vector3d> tx(x + 4), ty(y + 4);
  Eigen::Map<Eigen::Vector3d> rotation_part(y_minus_x), translation_part(y_minus_x + 3);
  rotation_part = so3::log(qx.conjugate() * qy);
  translation_part = qx.conjugate() * (ty - tx);
  return true;
}

bool Pose3Manifold::MinusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  // The plus Jacobian's quaternion columns are orthogonal with norm 1/2: its left inverse is 4 J^T.
  J.topLeftCorner<3, 4>() = 4.0 * quaternionPlusJacobian(x).transpose();
  J.bottomRightCorner<3, 3>() = quaternionOf(x).toRotationMatrix().transpose();
  return true;
}

}  // namespace mvp
