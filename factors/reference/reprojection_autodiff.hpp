#pragma once
// Autodiff twin of PixelReprojectionCost for a Kannala-Brandt camera (the camera interface is not
// templated, so the projection is written out here), the reference for the analytic Jacobians' tests
// and speed-up benchmark. Not registered: not a plugin.
#include <ceres/autodiff_cost_function.h>

#include <vector>

#include "core/geometry/se3.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp::reference {

struct ReprojectionAutodiff {
  // `kb` is KannalaBrandt::parameters(): fx fy cx cy k1 k2 k3 k4.
  static ceres::CostFunction* Create(const std::vector<double>& kb, const SE3& T_imu_cam, const Eigen::Vector2d& uv,
                                     double sigma_px) {
    const SE3 T_cam_imu = T_imu_cam.inverse();
    ReprojectionAutodiff* functor = new ReprojectionAutodiff;
    for (int i = 0; i < 8; ++i) functor->kb[i] = kb[i];
    functor->R_cam_imu = T_cam_imu.rotation();
    functor->t_cam_imu = T_cam_imu.translation();
    functor->uv = uv;
    functor->inv_sigma = 1.0 / sigma_px;
    return new ceres::AutoDiffCostFunction<ReprojectionAutodiff, 2, 7, 3>(functor);
  }

  template <typename T>
  bool operator()(const T* x, const T* point, T* residual) const {
    using std::atan2;
    using std::sqrt;
    const Eigen::Map<const jet::Vector3<T>> p_world(point);
    const jet::Vector3<T> p_body = jet::quaternion(x).conjugate() * (p_world - jet::translation(x));
    const jet::Vector3<T> p = R_cam_imu.cast<T>() * p_body + t_cam_imu.cast<T>();
    const T r = sqrt(p.x() * p.x() + p.y() * p.y());
    const T theta = atan2(r, p.z());
    const T t2 = theta * theta;
    const T theta_d = theta * (T(1.0) + t2 * (T(kb[4]) + t2 * (T(kb[5]) + t2 * (T(kb[6]) + t2 * T(kb[7])))));
    const T scale = theta_d / r;  // the benchmark and tests keep points off the optical axis
    residual[0] = T(inv_sigma) * (T(kb[0]) * scale * p.x() + T(kb[2]) - T(uv.x()));
    residual[1] = T(inv_sigma) * (T(kb[1]) * scale * p.y() + T(kb[3]) - T(uv.y()));
    return true;
  }

  double kb[8];
  Eigen::Matrix3d R_cam_imu;
  Eigen::Vector3d t_cam_imu;
  Eigen::Vector2d uv;
  double inv_sigma;
};

}  // namespace mvp::reference
