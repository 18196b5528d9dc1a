#include "core/camera/pinhole_radtan.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace mvp {

PinholeRadtan::PinholeRadtan(int width, int height, const std::array<double, 4>& fx_fy_cx_cy,
                             const std::array<double, 4>& k1_k2_p1_p2, double max_incidence_cap)
    : CameraModel(width, height),
      fx_(fx_fy_cx_cy[0]),
      fy_(fx_fy_cx_cy[1]),
      cx_(fx_fy_cx_cy[2]),
      cy_(fx_fy_cx_cy[3]),
      k1_(k1_k2_p1_p2[0]),
      k2_(k1_k2_p1_p2[1]),
      p1_(k1_k2_p1_p2[2]),
      p2_(k1_k2_p1_p2[3]) {
  max_angle_ = std::min({largestMonotonicAngle(), max_incidence_cap, kWidestIncidence});
  max_radius_ = std::tan(max_angle_);
}

std::vector<double> PinholeRadtan::parameters() const { return {fx_, fy_, cx_, cy_, k1_, k2_, p1_, p2_}; }

double PinholeRadtan::largestMonotonicAngle() const {
  // Radial map r -> r (1 + k1 r^2 + k2 r^4) has derivative 1 + 3 k1 r^2 + 5 k2 r^4; past its first
  // zero distant rays fold back onto the image. Scan by angle (r = tan) and bisect the sign change.
  const auto derivative = [&](double angle) {
    const double r2 = std::tan(angle) * std::tan(angle);
    return 1.0 + r2 * (3.0 * k1_ + 5.0 * k2_ * r2);
  };
  constexpr int kSteps = 1800;  // 0.05 degree
  const double step = kWidestIncidence / kSteps;
  for (int i = 1; i <= kSteps; ++i) {
    const double angle = i * step;
    if (derivative(angle) > 0.0) continue;
    double lo = angle - step;
    double hi = angle;
    for (int iteration = 0; iteration < 60; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      (derivative(mid) > 0.0 ? lo : hi) = mid;
    }
    return lo;
  }
  return kWidestIncidence;
}

Eigen::Vector2d PinholeRadtan::distort(const Eigen::Vector2d& xy, Eigen::Matrix2d* jacobian) const {
  const double x = xy.x();
  const double y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1_ + k2_ * r2);
  const Eigen::Vector2d distorted(x * radial + 2.0 * p1_ * x * y + p2_ * (r2 + 2.0 * x * x),
                                  y * radial + p1_ * (r2 + 2.0 * y * y) + 2.0 * p2_ * x * y);
  if (jacobian) {
    const double dradial_dr2 = k1_ + 2.0 * k2_ * r2;  // d radial / d x = 2 x dradial_dr2
    *jacobian << radial + 2.0 * x * x * dradial_dr2 + 2.0 * p1_ * y + 6.0 * p2_ * x,
                 2.0 * x * y * dradial_dr2 + 2.0 * p1_ * x + 2.0 * p2_ * y,
                 2.0 * x * y * dradial_dr2 + 2.0 * p1_ * x + 2.0 * p2_ * y,
                 radial + 2.0 * y * y * dradial_dr2 + 6.0 * p1_ * y + 2.0 * p2_ * x;
  }
  return distorted;
}

bool PinholeRadtan::project(const Eigen::Vector3d& p_cam, Eigen::Vector2d* uv,
                            Eigen::Matrix<double, 2, 3>* jacobian) const {
  const double z = p_cam.z();
  if (!(z > 0.0) || !p_cam.allFinite()) return false;
  const Eigen::Vector2d xy(p_cam.x() / z, p_cam.y() / z);
  if (xy.norm() > max_radius_) return false;
  Eigen::Matrix2d ddistort;
  const Eigen::Vector2d distorted = distort(xy, jacobian ? &ddistort : nullptr);
  *uv = Eigen::Vector2d(fx_ * distorted.x() + cx_, fy_ * distorted.y() + cy_);
  if (jacobian) {
    Eigen::Matrix<double, 2, 3> dxy_dp;
    dxy_dp << 1.0 / z, 0.0, -xy.x() / z,
              0.0, 1.0 / z, -xy.y() / z;
    *jacobian = Eigen::Vector2d(fx_, fy_).asDiagonal() * ddistort * dxy_dp;
  }
  return true;
}

bool PinholeRadtan::unproject(const Eigen::Vector2d& uv, Eigen::Vector3d* bearing) const {
  const Eigen::Vector2d target((uv.x() - cx_) / fx_, (uv.y() - cy_) / fy_);
  if (!target.allFinite()) return false;
  // Newton on distort(xy) = target from the distorted point, halving steps that do not reduce the
  // residual (the map is only locally invertible far from the centre).
  Eigen::Vector2d xy = target;
  Eigen::Matrix2d J;
  Eigen::Vector2d residual = distort(xy, &J) - target;
  for (int iteration = 0; iteration < 50 && residual.norm() > 1e-15; ++iteration) {
    const Eigen::Vector2d step = J.partialPivLu().solve(residual);
    double length = 1.0;
    Eigen::Vector2d candidate = xy - step;
    Eigen::Vector2d candidate_residual = distort(candidate) - target;
    while (candidate_residual.norm() >= residual.norm() && length > 1e-6) {
      length *= 0.5;
      candidate = xy - length * step;
      candidate_residual = distort(candidate) - target;
    }
    if (candidate_residual.norm() >= residual.norm()) break;  // no progress: at the rounding floor
    xy = candidate;
    residual = distort(xy, &J) - target;
  }
  // Accept only a converged point inside the valid range; anything else is a spurious fold.
  if (!xy.allFinite() || residual.norm() > 1e-10 || xy.norm() > max_radius_) return false;
  *bearing = Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
  return true;
}

}  // namespace mvp
