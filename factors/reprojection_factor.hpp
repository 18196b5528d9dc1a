#pragma once
// `reprojection`: map point L(j) observed in any camera of the rig from body pose X(i); the camera pose
// is X(i) * T_imu_cam (fixed extrinsics), so the back camera constrains the same body state as the front.
//
// Residual choice. The default is the pixel error through the camera model: the Kannala-Brandt model
// projects rays up to ~100 degrees off-axis (the 200-degree lenses) with an exact Jacobian, and the
// detector's noise is isotropic in pixels, so the pixel residual is the correctly weighted one. Its one
// weakness is that a point moved outside the model's range during optimization cannot be projected
// (Ceres then rejects the step). The `bearing` residual has no such edge: it is the tangent-plane error of
// the unit ray at the measured bearing, mapped to pixels by the projection's local Jacobian there (so it
// is weighted like the pixel error near the measurement); it is valid within 90 degrees of the
// measured ray, and never fails for points behind the optical plane.
#include <ceres/sized_cost_function.h>

#include <memory>

#include "core/camera/camera_model.hpp"
#include "core/geometry/se3.hpp"
#include "core/rig.hpp"
#include "factors/factor.hpp"

namespace mvp {

enum class ReprojectionResidual { kPixel, kBearing };

// Parameter blocks: body pose (7), point (3). Residual 2, whitened by 1 / sigma_px.
class PixelReprojectionCost final : public ceres::SizedCostFunction<2, 7, 3> {
 public:
  static PixelReprojectionCost* Create(std::shared_ptr<const CameraModel> camera, const SE3& T_imu_cam,
                                       const Eigen::Vector2d& uv, double sigma_px);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  PixelReprojectionCost(std::shared_ptr<const CameraModel> camera, const SE3& T_imu_cam, const Eigen::Vector2d& uv,
                        double sigma_px);
  std::shared_ptr<const CameraModel> camera_;
  Eigen::Matrix3d R_cam_imu_;
  Eigen::Vector3d t_cam_imu_;
  Eigen::Vector2d uv_;
  double inv_sigma_;
};

class BearingReprojectionCost final : public ceres::SizedCostFunction<2, 7, 3> {
 public:
  // Throws mvp::Error when the pixel has no ray or its ray cannot be projected.
  static BearingReprojectionCost* Create(const CameraModel& camera, const SE3& T_imu_cam, const Eigen::Vector2d& uv,
                                         double sigma_px);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  BearingReprojectionCost(const Eigen::Matrix<double, 2, 3>& weighted_tangent, const SE3& T_imu_cam);
  Eigen::Matrix<double, 2, 3> weighted_tangent_;  // (1/sigma) J_pixel_tangent * T^T
  Eigen::Matrix3d R_cam_imu_;
  Eigen::Vector3d t_cam_imu_;
};

class ReprojectionFactor final : public Factor {
 public:
  ReprojectionFactor() = default;
  ReprojectionFactor(Key pose, Key point, const RigCamera& camera, const Eigen::Vector2d& uv, double sigma_px,
                     ReprojectionResidual residual = ReprojectionResidual::kPixel);

  std::string type() const override { return "reprojection"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: camera (index in the rig), uv [u, v], sigma_px (default 1), residual pixel|bearing.
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  void check() const;
  std::shared_ptr<const CameraModel> camera_;
  SE3 T_imu_cam_;
  Eigen::Vector2d uv_ = Eigen::Vector2d::Zero();
  double sigma_px_ = 1.0;
  ReprojectionResidual residual_ = ReprojectionResidual::kPixel;
};

}  // namespace mvp
