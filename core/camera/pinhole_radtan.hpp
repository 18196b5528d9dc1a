#pragma once
// Pinhole camera with radial-tangential distortion (Kalibr "pinhole" + "radtan", EuRoC), on the
// normalized image point (x/z, y/z):
//   x_d = x (1 + k1 r^2 + k2 r^4) + 2 p1 x y + p2 (r^2 + 2 x^2),  y_d = y (...) + p1 (r^2 + 2 y^2) + 2 p2 x y
// Only points in front of the camera (z > 0) project.
#include <array>
#include <numbers>

#include "core/camera/camera_model.hpp"

namespace mvp {

class PinholeRadtan : public CameraModel {
 public:
  // The pinhole projection diverges at 90 degrees; this is the widest angle the model ever accepts.
  static constexpr double kWidestIncidence = 89.0 * std::numbers::pi / 180.0;

  // `max_incidence_cap` can narrow the field of view further.
  PinholeRadtan(int width, int height, const std::array<double, 4>& fx_fy_cx_cy,
                const std::array<double, 4>& k1_k2_p1_p2, double max_incidence_cap = kWidestIncidence);

  bool project(const Eigen::Vector3d& p_cam, Eigen::Vector2d* uv,
               Eigen::Matrix<double, 2, 3>* jacobian = nullptr) const override;
  bool unproject(const Eigen::Vector2d& uv, Eigen::Vector3d* bearing) const override;
  double maxIncidenceAngle() const override { return max_angle_; }

  std::string modelName() const override { return "pinhole_radtan"; }
  // fx fy cx cy k1 k2 p1 p2
  std::vector<double> parameters() const override;
  std::unique_ptr<CameraModel> clone() const override { return std::make_unique<PinholeRadtan>(*this); }

  // The distortion on the normalized image plane, with its 2x2 Jacobian when asked.
  Eigen::Vector2d distort(const Eigen::Vector2d& xy, Eigen::Matrix2d* jacobian = nullptr) const;

 private:
  double largestMonotonicAngle() const;

  double fx_, fy_, cx_, cy_;
  double k1_, k2_, p1_, p2_;
  double max_angle_;
  double max_radius_;  // tan(max_angle_) on the normalized plane
};

}  // namespace mvp
