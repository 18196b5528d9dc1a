#include "core/geometry/se3.hpp"

#include "core/geometry/so3.hpp"

namespace mvp {

SE3::SE3() : q_(Eigen::Quaterniond::Identity()), t_(Eigen::Vector3d::Zero()) {}

SE3::SE3(const Eigen::Quaterniond& q, const Eigen::Vector3d& t) : q_(q.normalized()), t_(t) {}

SE3::SE3(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) : q_(Eigen::Quaterniond(R).normalized()), t_(t) {}

SE3 SE3::fromMatrix(const Eigen::Matrix4d& T) {
  return SE3(so3::orthonormalize(T.topLeftCorner<3, 3>()), Eigen::Vector3d(T.topRightCorner<3, 1>()));
}

Eigen::Matrix4d SE3::matrix() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = rotation();
  T.topRightCorner<3, 1>() = t_;
  return T;
}

SE3 SE3::inverse() const {
  const Eigen::Quaterniond q_inv = q_.conjugate();
  return SE3(q_inv, -(q_inv * t_));
}

SE3 SE3::operator*(const SE3& other) const { return SE3(q_ * other.q_, t_ + q_ * other.t_); }

Eigen::Vector3d SE3::operator*(const Eigen::Vector3d& p) const { return q_ * p + t_; }

SE3 SE3::exp(const Vector6d& xi) {
  const Eigen::Vector3d phi = xi.head<3>();
  const Eigen::Vector3d rho = xi.tail<3>();
  // The SE(3) "V" matrix equals the SO(3) left Jacobian.
  return SE3(so3::expQuaternion(phi), so3::leftJacobian(phi) * rho);
}

Vector6d SE3::log() const {
  const Eigen::Vector3d phi = so3::log(q_);
  Vector6d xi;
  xi << phi, so3::leftJacobianInverse(phi) * t_;
  return xi;
}

Matrix6d SE3::adjoint() const {
  // With [phi; rho] ordering: [R 0; t^ R  R].
  const Eigen::Matrix3d R = rotation();
  Matrix6d Ad = Matrix6d::Zero();
  Ad.topLeftCorner<3, 3>() = R;
  Ad.bottomRightCorner<3, 3>() = R;
  Ad.bottomLeftCorner<3, 3>() = so3::hat(t_) * R;
  return Ad;
}

}  // namespace mvp
