#pragma once
// Rigid transform T_a_b (maps points from frame b to frame a), stored as a unit quaternion and a
// translation. Tangent vectors are ordered [phi (rotation, 3); rho (translation, 3)], GTSAM-style,
// with the right perturbation convention: T * exp(xi).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mvp {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

class SE3 {
 public:
  SE3();  // identity
  SE3(const Eigen::Quaterniond& q, const Eigen::Vector3d& t);
  SE3(const Eigen::Matrix3d& R, const Eigen::Vector3d& t);
  // From a 4x4 homogeneous matrix; the rotation block is re-orthonormalized.
  static SE3 fromMatrix(const Eigen::Matrix4d& T);
  static SE3 identity() { return SE3(); }

  const Eigen::Quaterniond& quaternion() const { return q_; }
  Eigen::Matrix3d rotation() const { return q_.toRotationMatrix(); }
  const Eigen::Vector3d& translation() const { return t_; }
  Eigen::Vector3d& translation() { return t_; }
  void setQuaternion(const Eigen::Quaterniond& q) { q_ = q.normalized(); }
  Eigen::Matrix4d matrix() const;

  SE3 inverse() const;
  SE3 operator*(const SE3& other) const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const;

  static SE3 exp(const Vector6d& xi);
  Vector6d log() const;
  // Adjoint: T exp(xi) T^-1 = exp(Ad(T) xi).
  Matrix6d adjoint() const;

 private:
  Eigen::Quaterniond q_;
  Eigen::Vector3d t_;
};

}  // namespace mvp
