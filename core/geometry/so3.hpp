#pragma once
// SO(3) on Eigen: exp/log, hat/vee and the right/left Jacobians. Written by hand because Sophus is not
// packaged for Debian 12. Tangent vectors are rotation vectors (axis * angle, radians).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mvp::so3 {

Eigen::Matrix3d hat(const Eigen::Vector3d& w);
Eigen::Vector3d vee(const Eigen::Matrix3d& W);

Eigen::Matrix3d exp(const Eigen::Vector3d& w);
Eigen::Quaterniond expQuaternion(const Eigen::Vector3d& w);
// Rotation vector of R, angle in [0, pi]. R must be orthonormal (it is re-orthonormalized first).
Eigen::Vector3d log(const Eigen::Matrix3d& R);
Eigen::Vector3d log(const Eigen::Quaterniond& q);

// Right Jacobian Jr(w): exp(w + dw) ~= exp(w) exp(Jr(w) dw). Left: exp(w + dw) ~= exp(Jl(w) dw) exp(w).
Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& w);
Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& w);
Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& w);
Eigen::Matrix3d leftJacobianInverse(const Eigen::Vector3d& w);

// Nearest rotation matrix (SVD), for matrices read from files or accumulated in long products.
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& M);

}  // namespace mvp::so3
