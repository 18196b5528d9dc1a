#include "core/camera/camera_model.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {

bool CameraModel::inFieldOfView(const Eigen::Vector3d& p_cam) const {
  const double norm = p_cam.norm();
  if (!(norm > 0.0)) return false;
  const double angle = std::acos(std::clamp(p_cam.z() / norm, -1.0, 1.0));
  if (angle > maxIncidenceAngle()) return false;
  Eigen::Vector2d uv;
  if (!project(p_cam, &uv)) return false;
  return uv.x() >= 0.0 && uv.y() >= 0.0 && uv.x() <= width_ - 1.0 && uv.y() <= height_ - 1.0;
}

}  // namespace mvp
