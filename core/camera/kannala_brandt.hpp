#pragma once
// Kannala-Brandt fisheye with four radial terms (Kalibr "pinhole" + "equidistant"):
//   theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),  u = fx theta_d x/r + cx, ...
// with theta = atan2(r, z), so rays beyond 90 degrees off-axis (z < 0) are handled; the Hilti lenses
// see about 100 degrees. The valid range ends where theta_d(theta) stops increasing.
#include <array>
#include <numbers>

#include "core/camera/camera_model.hpp"

namespace mvp {

class KannalaBrandt : public CameraModel {
 public:
  // `max_incidence_cap` limits the field of view below what the polynomial allows (e.g. the lens's
  // real field of view); the model never goes beyond pi or its monotonic range.
  KannalaBrandt(int width, int height, const std::array<double, 4>& fx_fy_cx_cy,
                const std::array<double, 4>& k1_k4, double max_incidence_cap = std::numbers::pi);

  bool project(const Eigen::Vector3d& p_cam, Eigen::Vector2d* uv,
               Eigen::Matrix<double, 2, 3>* jacobian = nullptr) const override;
  bool unproject(const Eigen::Vector2d& uv, Eigen::Vector3d* bearing) const override;
  double maxIncidenceAngle() const override { return max_theta_; }

  std::string modelName() const override { return "kannala_brandt"; }
  // fx fy cx cy k1 k2 k3 k4
  std::vector<double> parameters() const override;
  std::unique_ptr<CameraModel> clone() const override { return std::make_unique<KannalaBrandt>(*this); }

  // The distortion polynomial theta_d(theta) and its derivative.
  double distortedAngle(double theta) const;
  double distortedAngleDerivative(double theta) const;

 private:
  double largestMonotonicAngle() const;
  // theta with distortedAngle(theta) == theta_d on [0, max_theta_]; false when theta_d is beyond it.
  bool undistortAngle(double theta_d, double* theta) const;

  double fx_, fy_, cx_, cy_;
  std::array<double, 4> k_;
  double max_theta_;
  double max_theta_d_;  // distortedAngle(max_theta_)
};

}  // namespace mvp
