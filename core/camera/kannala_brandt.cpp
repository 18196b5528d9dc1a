#include "core/camera/kannala_brandt.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {
namespace {

// Below this ratio r / |p| the ray is treated as on the optical axis, where x/r is 0/0; the Jacobian
// is then its limit (the pinhole one), exact to O((r/|p|)^2).
constexpr double kOnAxis = 1e-10;

}  // namespace

KannalaBrandt::KannalaBrandt(int width, int height, const std::array<double, 4>& fx_fy_cx_cy,
                             const std::array<double, 4>& k1_k4, double max_incidence_cap)
    : CameraModel(width, height),
      fx_(fx_fy_cx_cy[0]),
      fy_(fx_fy_cx_cy[1]),
      cx_(fx_fy_cx_cy[2]),
      cy_(fx_fy_cx_cy[3]),
      k_(k1_k4) {
  max_theta_ = std::min({largestMonotonicAngle(), max_incidence_cap, std::numbers::pi});
  max_theta_d_ = distortedAngle(max_theta_);
}

std::vector<double> KannalaBrandt::parameters() const { return {fx_, fy_, cx_, cy_, k_[0], k_[1], k_[2], k_[3]}; }

double KannalaBrandt::distortedAngle(double theta) const {
  const double t2 = theta * theta;
  return theta * (1.0 + t2 * (k_[0] + t2 * (k_[1] + t2 * (k_[2] + t2 * k_[3]))));
}

double KannalaBrandt::distortedAngleDerivative(double theta) const {
  const double t2 = theta * theta;
  return 1.0 + t2 * (3.0 * k_[0] + t2 * (5.0 * k_[1] + t2 * (7.0 * k_[2] + t2 * 9.0 * k_[3])));
}

double KannalaBrandt::largestMonotonicAngle() const {
  // The derivative is 1 at theta = 0; scan for its first non-positive sample, then bisect the sign change.
  // 0.05 degree steps: a calibrated lens's derivative has no dips narrower than that.
  constexpr int kSteps = 3600;
  const double step = std::numbers::pi / kSteps;
  for (int i = 1; i <= kSteps; ++i) {
    const double theta = i * step;
    if (distortedAngleDerivative(theta) > 0.0) continue;
    double lo = theta - step;
    double hi = theta;
    for (int iteration = 0; iteration < 60; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      (distortedAngleDerivative(mid) > 0.0 ? lo : hi) = mid;
    }
    return lo;
  }
  return std::numbers::pi;
}

bool KannalaBrandt::project(const Eigen::Vector3d& p_cam, Eigen::Vector2d* uv,
                            Eigen::Matrix<double, 2, 3>* jacobian) const {
  const double x = p_cam.x();
  const double y = p_cam.y();
  const double z = p_cam.z();
  const double r2 = x * x + y * y;
  const double r = std::sqrt(r2);
  const double rho2 = r2 + z * z;
  if (!(rho2 > 0.0) || !std::isfinite(rho2)) return false;
  const double theta = std::atan2(r, z);
  if (theta > max_theta_) return false;

  if (r < kOnAxis * std::sqrt(rho2)) {
    // On the axis behind the camera every azimuth is equally right: no single pixel.
    if (z <= 0.0) return false;
    *uv = Eigen::Vector2d(fx_ * x / z + cx_, fy_ * y / z + cy_);
    if (jacobian) {
      *jacobian << fx_ / z, 0.0, -fx_ * x / (z * z),
                   0.0, fy_ / z, -fy_ * y / (z * z);
    }
    return true;
  }

  const double theta_d = distortedAngle(theta);
  const double scale = theta_d / r;  // pixel radius per unit r, over the focal length
  *uv = Eigen::Vector2d(fx_ * scale * x + cx_, fy_ * scale * y + cy_);
  if (jacobian) {
    const double dtheta_d = distortedAngleDerivative(theta);
    // d theta / dr = z / rho^2, d theta / dz = -r / rho^2.
    const double dscale_dr = dtheta_d * z / (rho2 * r) - theta_d / r2;
    const double dscale_dz = -dtheta_d / rho2;
    const Eigen::RowVector3d dscale(dscale_dr * x / r, dscale_dr * y / r, dscale_dz);
    jacobian->row(0) = fx_ * (x * dscale + Eigen::RowVector3d(scale, 0.0, 0.0));
    jacobian->row(1) = fy_ * (y * dscale + Eigen::RowVector3d(0.0, scale, 0.0));
  }
  return true;
}

bool KannalaBrandt::undistortAngle(double theta_d, double* theta) const {
  // A pixel projected from the very edge may land a rounding error beyond it.
  constexpr double kEdgeTolerance = 1e-12;
  if (theta_d > max_theta_d_ * (1.0 + kEdgeTolerance)) return false;
  if (theta_d >= max_theta_d_) {
    *theta = max_theta_;
    return true;
  }
  // Safeguarded Newton: f is increasing on [0, max_theta_], so a bracket always holds the root and a
  // bisection step replaces any Newton step that would leave it.
  double lo = 0.0;
  double hi = max_theta_;
  double t = std::min(theta_d, max_theta_);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double residual = distortedAngle(t) - theta_d;
    if (residual == 0.0) break;
    (residual > 0.0 ? hi : lo) = t;
    const double slope = distortedAngleDerivative(t);
    double next = slope > 0.0 ? t - residual / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - t) <= 1e-15 * std::max(1.0, t);
    t = next;
    if (converged) break;
  }
  *theta = t;
  return true;
}

bool KannalaBrandt::unproject(const Eigen::Vector2d& uv, Eigen::Vector3d* bearing) const {
  const double mx = (uv.x() - cx_) / fx_;
  const double my = (uv.y() - cy_) / fy_;
  const double theta_d = std::sqrt(mx * mx + my * my);
  if (!std::isfinite(theta_d)) return false;
  if (theta_d == 0.0) {
    *bearing = Eigen::Vector3d::UnitZ();
    return true;
  }
  double theta = 0.0;
  if (!undistortAngle(theta_d, &theta)) return false;
  const double s = std::sin(theta) / theta_d;
  *bearing = Eigen::Vector3d(s * mx, s * my, std::cos(theta));
  return true;
}

}  // namespace mvp
