#include "core/geometry/so3.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace mvp::so3 {
namespace {

// Below this angle the closed forms lose digits to cancellation; their Taylor series (to theta^4) are
// exact to double precision there.
constexpr double kSmallAngle = 1e-3;

// (1 - cos t) / t^2
double coeffOneMinusCos(double theta) {
  const double t2 = theta * theta;
  if (theta < kSmallAngle) return 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
  return (1.0 - std::cos(theta)) / t2;
}

// (t - sin t) / t^3
double coeffTMinusSin(double theta) {
  const double t2 = theta * theta;
  if (theta < kSmallAngle) return 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  return (theta - std::sin(theta)) / (t2 * theta);
}

// 1/t^2 - (1 + cos t) / (2 t sin t), the W^2 coefficient of the inverse Jacobians.
double coeffInverse(double theta) {
  const double t2 = theta * theta;
  if (theta < kSmallAngle) return 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  return 1.0 / t2 - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
}

}  // namespace

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(),
       w.z(), 0.0, -w.x(),
       -w.y(), w.x(), 0.0;
  return W;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& W) { return Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)); }

Eigen::Quaterniond expQuaternion(const Eigen::Vector3d& w) {
  const double theta = w.norm();
  const double half = 0.5 * theta;
  // sin(theta/2) / theta, with its series near 0.
  const double scale = theta < kSmallAngle ? 0.5 - theta * theta / 48.0 : std::sin(half) / theta;
  Eigen::Quaterniond q(std::cos(half), scale * w.x(), scale * w.y(), scale * w.z());
  return q.normalized();
}

Eigen::Matrix3d exp(const Eigen::Vector3d& w) {
  // The quaternion path keeps the result orthonormal to rounding for every angle.
  return expQuaternion(w).toRotationMatrix();
}

Eigen::Vector3d log(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  // q and -q are the same rotation; the one with w >= 0 gives the angle in [0, pi].
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double sin_half = v.norm();
  // atan2 stays well conditioned near pi, where acos of the trace does not.
  const double theta = 2.0 * std::atan2(sin_half, q.w());
  if (sin_half < kSmallAngle) {
    // theta / sin(theta/2) = 2 atan(x) / (x w) with x = sin_half / w: its series avoids 0/0 at identity.
    const double x2 = sin_half * sin_half / (q.w() * q.w());
    return (2.0 / q.w()) * (1.0 - x2 / 3.0 + x2 * x2 / 5.0) * v;
  }
  return (theta / sin_half) * v;
}

Eigen::Vector3d log(const Eigen::Matrix3d& R) {
  // Eigen's matrix-to-quaternion conversion picks the best-conditioned branch (Shepperd), so it is
  // accurate near pi as well.
  return log(Eigen::Quaterniond(orthonormalize(R)));
}

Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& w) {
  const double theta = w.norm();
  const Eigen::Matrix3d W = hat(w);
  return Eigen::Matrix3d::Identity() - coeffOneMinusCos(theta) * W + coeffTMinusSin(theta) * W * W;
}

Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& w) { return rightJacobian(-w); }

Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& w) {
  const double theta = w.norm();
  const Eigen::Matrix3d W = hat(w);
  return Eigen::Matrix3d::Identity() + 0.5 * W + coeffInverse(theta) * W * W;
}

Eigen::Matrix3d leftJacobianInverse(const Eigen::Vector3d& w) { return rightJacobianInverse(-w); }

Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  // Flip the weakest axis if needed so the result is a rotation, not a reflection.
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

}  // namespace mvp::so3
