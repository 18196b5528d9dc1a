#include "factors/reprojection_factor.hpp"

#include <Eigen/Geometry>

#include "core/geometry/so3.hpp"
#include "core/variables/pose3_manifold.hpp"
#include "factors/config_reading.hpp"

namespace mvp {
namespace {

using Matrix26 = Eigen::Matrix<double, 2, 6, Eigen::RowMajor>;
using Matrix23 = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;

struct CameraPoint {
  Eigen::Matrix3d R_world_body;
  Eigen::Vector3d p_body;
  Eigen::Vector3d p_cam;
};

CameraPoint toCamera(double const* const* parameters, const Eigen::Matrix3d& R_cam_imu, const Eigen::Vector3d& t_cam_imu) {
  const double* x = parameters[0];
  CameraPoint c;
  c.R_world_body = Eigen::Quaterniond(x[3], x[0], x[1], x[2]).toRotationMatrix();
  const Eigen::Map<const Eigen::Vector3d> t(x + 4), p_world(parameters[1]);
  c.p_body = c.R_world_body.transpose() * (p_world - t);
  c.p_cam = R_cam_imu * c.p_body + t_cam_imu;
  return c;
}

// d p_cam / d [phi, rho] of the body pose (right perturbation) and d p_cam / d p_world, then the
// residual's Jacobians `d_residual_d_pcam` times those, written in Ceres' ambient layout.
void writeJacobians(const CameraPoint& c, const Eigen::Matrix3d& R_cam_imu, const Matrix23& d_residual_d_pcam,
                    double const* const* parameters, double** jacobians) {
  if (jacobians[0]) {
    Matrix26 J;
    J.leftCols<3>() = d_residual_d_pcam * R_cam_imu * so3::hat(c.p_body);
    J.rightCols<3>() = -d_residual_d_pcam * R_cam_imu;
    liftPoseJacobian<2>(parameters[0], J, jacobians[0]);
  }
  if (jacobians[1]) {
    Eigen::Map<Matrix23>{jacobians[1]} = d_residual_d_pcam * R_cam_imu * c.R_world_body.transpose();
  }
}

}  // namespace

PixelReprojectionCost* PixelReprojectionCost::Create(std::shared_ptr<const CameraModel> camera, const SE3& T_imu_cam,
                                                     const Eigen::Vector2d& uv, double sigma_px) {
  return new PixelReprojectionCost(std::move(camera), T_imu_cam, uv, sigma_px);
}

PixelReprojectionCost::PixelReprojectionCost(std::shared_ptr<const CameraModel> camera, const SE3& T_imu_cam,
                                             const Eigen::Vector2d& uv, double sigma_px)
    : camera_(std::move(camera)), uv_(uv), inv_sigma_(1.0 / sigma_px) {
  const SE3 T_cam_imu = T_imu_cam.inverse();
  R_cam_imu_ = T_cam_imu.rotation();
  t_cam_imu_ = T_cam_imu.translation();
}

bool PixelReprojectionCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const CameraPoint c = toCamera(parameters, R_cam_imu_, t_cam_imu_);
  Eigen::Vector2d uv;
  Eigen::Matrix<double, 2, 3> J_project;
  if (!camera_->project(c.p_cam, &uv, jacobians ? &J_project : nullptr)) return false;
  residuals[0] = inv_sigma_ * (uv.x() - uv_.x());
  residuals[1] = inv_sigma_ * (uv.y() - uv_.y());
  if (jacobians) writeJacobians(c, R_cam_imu_, Matrix23(inv_sigma_ * J_project), parameters, jacobians);
  return true;
}

BearingReprojectionCost* BearingReprojectionCost::Create(const CameraModel& camera, const SE3& T_imu_cam,
                                                         const Eigen::Vector2d& uv, double sigma_px) {
  Eigen::Vector3d bearing;
  Eigen::Vector2d reprojected;
  Eigen::Matrix<double, 2, 3> J_project;
  if (!camera.unproject(uv, &bearing) || !camera.project(bearing, &reprojected, &J_project)) {
    throw Error("reprojection factor", "uv", "the pixel has no ray in the camera model");
  }
  // Orthonormal basis of the plane perpendicular to the measured ray.
  const Eigen::Vector3d helper = std::abs(bearing.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Eigen::Matrix<double, 3, 2> tangent;
  tangent.col(0) = bearing.cross(helper).normalized();
  tangent.col(1) = bearing.cross(tangent.col(0));
  // For a unit ray, d pixel / d (tangent coordinates) = J_project * tangent.
  const Eigen::Matrix2d pixels_per_tangent = J_project * tangent;
  return new BearingReprojectionCost((pixels_per_tangent * tangent.transpose()) / sigma_px, T_imu_cam);
}

BearingReprojectionCost::BearingReprojectionCost(const Eigen::Matrix<double, 2, 3>& weighted_tangent,
                                                 const SE3& T_imu_cam)
    : weighted_tangent_(weighted_tangent) {
  const SE3 T_cam_imu = T_imu_cam.inverse();
  R_cam_imu_ = T_cam_imu.rotation();
  t_cam_imu_ = T_cam_imu.translation();
}

bool BearingReprojectionCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const CameraPoint c = toCamera(parameters, R_cam_imu_, t_cam_imu_);
  const double range = c.p_cam.norm();
  if (!(range > 0.0)) return false;
  const Eigen::Vector3d ray = c.p_cam / range;
  Eigen::Map<Eigen::Vector2d>{residuals} = weighted_tangent_ * ray;
  if (jacobians) {
    const Eigen::Matrix3d d_ray = (Eigen::Matrix3d::Identity() - ray * ray.transpose()) / range;
    writeJacobians(c, R_cam_imu_, Matrix23(weighted_tangent_ * d_ray), parameters, jacobians);
  }
  return true;
}

ReprojectionFactor::ReprojectionFactor(Key pose, Key point, const RigCamera& camera, const Eigen::Vector2d& uv,
                                       double sigma_px, ReprojectionResidual residual)
    : camera_(camera.model), T_imu_cam_(camera.T_imu_cam), uv_(uv), sigma_px_(sigma_px), residual_(residual) {
  setKeys({pose, point}, 2);
  check();
}

void ReprojectionFactor::check() const {
  if (!camera_) throw Error("reprojection factor", "camera", "no camera model");
  requireFinite(uv_.data(), 2, "uv");
  requireFinite(&sigma_px_, 1, "sigma_px");
  if (!(sigma_px_ > 0.0)) throw Error("reprojection factor", "sigma_px", "must be positive");
}

std::unique_ptr<ceres::CostFunction> ReprojectionFactor::costFunction() const {
  if (residual_ == ReprojectionResidual::kBearing) {
    return std::unique_ptr<ceres::CostFunction>(BearingReprojectionCost::Create(*camera_, T_imu_cam_, uv_, sigma_px_));
  }
  return std::unique_ptr<ceres::CostFunction>(PixelReprojectionCost::Create(camera_, T_imu_cam_, uv_, sigma_px_));
}

void ReprojectionFactor::configure(const std::vector<Key>& keys, const ConfigNode& params,
                                   const FactorContext& context) {
  setKeys(keys, 2);
  if (!context.rig) params.fail("camera", "a reprojection factor needs the rig");
  const int index = params.getInRange<int>("camera", 0, 64);
  if (static_cast<std::size_t>(index) >= context.rig->cameras.size()) {
    params.fail("camera", "the rig has " + std::to_string(context.rig->cameras.size()) + " cameras");
  }
  const RigCamera& camera = context.rig->cameras[index];
  camera_ = camera.model;
  T_imu_cam_ = camera.T_imu_cam;
  uv_ = factor_config::vector<2>(params, "uv");
  sigma_px_ = params.get<double>("sigma_px", 1.0);
  const std::string residual = params.get<std::string>("residual", "pixel");
  if (residual == "pixel") residual_ = ReprojectionResidual::kPixel;
  else if (residual == "bearing") residual_ = ReprojectionResidual::kBearing;
  else params.fail("residual", "expected pixel or bearing, got '" + residual + "'");
  check();
}

MVP_REGISTER_FACTOR(ReprojectionFactor, "reprojection");

}  // namespace mvp
