#pragma once
// Templated pose helpers for the autodiff factors (T is double or ceres::Jet): reading the pose storage
// of pose3_manifold.hpp, yaw, angle wrapping, SO3 exp/log.
#include <ceres/rotation.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mvp::jet {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

template <typename T>
Eigen::Quaternion<T> quaternion(const T* x) {
  return Eigen::Quaternion<T>(x[3], x[0], x[1], x[2]);
}

template <typename T>
Vector3<T> translation(const T* x) {
  return Vector3<T>(x[4], x[5], x[6]);
}

// Swing-twist yaw about world z (see core/geometry/pose4dof.hpp); differences must go through wrap().
template <typename T>
T yaw(const Eigen::Quaternion<T>& q) {
  using std::atan2;
  return T(2.0) * atan2(q.z(), q.w());
}

// The angle wrapped into (-pi, pi], smooth everywhere but at the cut.
template <typename T>
T wrap(const T& angle) {
  using std::atan2;
  using std::cos;
  using std::sin;
  return atan2(sin(angle), cos(angle));
}

template <typename T>
Matrix3<T> yawRotation(const T& yaw) {
  using std::cos;
  using std::sin;
  Matrix3<T> R;
  R << cos(yaw), -sin(yaw), T(0.0), sin(yaw), cos(yaw), T(0.0), T(0.0), T(0.0), T(1.0);
  return R;
}

template <typename T>
Matrix3<T> exp(const Vector3<T>& w) {
  Matrix3<T> R;  // column-major, as ceres' raw-pointer form expects
  ceres::AngleAxisToRotationMatrix(w.data(), R.data());
  return R;
}

// Rotation vector of q, angle in [0, pi].
template <typename T>
Vector3<T> log(const Eigen::Quaternion<T>& q) {
  const T sign = q.w() < T(0.0) ? T(-1.0) : T(1.0);
  const T wxyz[4] = {sign * q.w(), sign * q.x(), sign * q.y(), sign * q.z()};
  Vector3<T> w;
  ceres::QuaternionToAngleAxis(wxyz, w.data());
  return w;
}

template <typename T>
Vector3<T> log(const Matrix3<T>& R) {
  Vector3<T> w;
  ceres::RotationMatrixToAngleAxis(R.data(), w.data());
  return w;
}

}  // namespace mvp::jet
