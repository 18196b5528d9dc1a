#include "frontend/matching/projection_matcher.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "frontend/features/descriptor_distance.hpp"

namespace mvp {

ProjectionMatcherParams ProjectionMatcherParams::fromConfig(const ConfigNode& node, const ProjectionMatcherParams& defaults) {
  ProjectionMatcherParams p = defaults;
  p.radius_px = node.getInRange<double>("radius_px", p.radius_px, 0.5, 200.0);
  p.max_distance = node.getInRange<int>("max_distance", p.max_distance, 1, 256);
  p.ratio = node.getInRange<double>("ratio", p.ratio, 0.1, 1.0);
  p.max_view_angle_deg = node.getInRange<double>("max_view_angle_deg", p.max_view_angle_deg, 1.0, 180.0);
  p.level_window = node.getInRange<int>("level_window", p.level_window, 0, 16);
  return p;
}

bool projectIntoCamera(const RigCamera& camera, const SE3& T_cam_world, const Eigen::Vector3d& p_world,
                       Eigen::Vector2d* uv) {
  if (!camera.model->project(T_cam_world * p_world, uv)) return false;
  const int u = static_cast<int>(std::floor(uv->x())), v = static_cast<int>(std::floor(uv->y()));
  if (u < 0 || v < 0 || u >= camera.model->width() || v >= camera.model->height()) return false;
  return camera.valid_mask.empty() || camera.valid_mask.at<unsigned char>(v, u) != 0;
}

std::vector<ProjectionMatch> matchByProjection(const std::vector<const MapPoint*>& points, const CameraFeatures& features,
                                               const RigCamera& camera, const SE3& T_world_imu,
                                               const ProjectionMatcherParams& params, const std::vector<bool>* taken,
                                               ProjectionStats* stats) {
  const SE3 T_world_cam = T_world_imu * camera.T_imu_cam;
  const SE3 T_cam_world = T_world_cam.inverse();
  const double min_view_cos = std::cos(params.max_view_angle_deg * std::numbers::pi / 180.0);
  // best[k]: the closest point claiming keypoint k.
  std::vector<ProjectionMatch> best(features.size(), ProjectionMatch{0, -1, std::numeric_limits<int>::max()});
  ProjectionStats local;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const MapPoint& point = *points[i];
    const Eigen::Vector3d ray = point.position - T_world_cam.translation();
    const double distance = ray.norm();
    // ORB-SLAM's 20 % slack on the scale range.
    if (distance < 0.8 * point.min_distance || distance > 1.2 * point.max_distance) continue;
    if (point.normal.squaredNorm() > 0 && ray.dot(point.normal) < min_view_cos * distance) continue;
    Eigen::Vector2d uv;
    if (!projectIntoCamera(camera, T_cam_world, point.position, &uv)) continue;
    ++local.in_view;
    const int level = point.predictLevel(distance, features.pyramid);
    const double radius = params.radius_px * features.pyramid.scale(level);
    int best_distance = std::numeric_limits<int>::max(), second_distance = std::numeric_limits<int>::max();
    int best_keypoint = -1;
    for (const int k : features.grid.query(uv, radius, level - params.level_window, level + params.level_window)) {
      if (taken && (*taken)[static_cast<std::size_t>(k)]) continue;
      const int d = descriptorDistance(point.descriptor.ptr<unsigned char>(), features.descriptor(static_cast<std::size_t>(k)));
      if (d < best_distance) {
        second_distance = best_distance;
        best_distance = d;
        best_keypoint = k;
      } else if (d < second_distance) {
        second_distance = d;
      }
    }
    if (best_keypoint < 0 || best_distance > params.max_distance) continue;
    if (second_distance != std::numeric_limits<int>::max() && best_distance > params.ratio * second_distance) continue;
    ProjectionMatch& claim = best[static_cast<std::size_t>(best_keypoint)];
    if (best_distance < claim.distance) claim = {i, best_keypoint, best_distance};
  }
  std::vector<ProjectionMatch> matches;
  for (const ProjectionMatch& m : best) {
    if (m.keypoint >= 0) matches.push_back(m);
  }
  local.matched = matches.size();
  if (stats) *stats = local;
  return matches;
}

}  // namespace mvp
