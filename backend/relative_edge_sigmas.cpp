#include "backend/relative_edge_sigmas.hpp"

#include <cmath>

#include "core/geometry/pose4dof.hpp"

namespace mvp {

std::pair<double, double> RelativeEdgeSigmas::between(const SE3& T_world_i, const SE3& T_world_j, bool over_seam) const {
  if (over_seam) return {seam_yaw_rad, seam_translation_m};
  const double travelled = (T_world_j.translation() - T_world_i.translation()).norm();
  const double turned = std::abs(std::remainder(yawOf(T_world_j.rotation()) - yawOf(T_world_i.rotation()), 2 * M_PI));
  return {yaw_rad + yaw_per_m * travelled + yaw_per_rad * turned, translation_m + translation_per_m * travelled};
}

RelativeEdgeSigmas RelativeEdgeSigmas::fromConfig(const ConfigNode& node) {
  RelativeEdgeSigmas s;
  s.yaw_rad = node.getInRange<double>("relative_sigma_yaw", s.yaw_rad, 1e-9, 10.0);
  s.yaw_per_m = node.getInRange<double>("relative_yaw_per_m", s.yaw_per_m, 0.0, 10.0);
  s.yaw_per_rad = node.getInRange<double>("relative_yaw_per_rad", s.yaw_per_rad, 0.0, 10.0);
  s.translation_m = node.getInRange<double>("relative_sigma_translation", s.translation_m, 1e-9, 100.0);
  s.translation_per_m = node.getInRange<double>("relative_translation_per_m", s.translation_per_m, 0.0, 10.0);
  s.seam_yaw_rad = node.getInRange<double>("seam_sigma_yaw", s.seam_yaw_rad, 1e-9, 10.0);
  s.seam_translation_m = node.getInRange<double>("seam_sigma_translation", s.seam_translation_m, 1e-9, 1000.0);
  return s;
}

}  // namespace mvp
