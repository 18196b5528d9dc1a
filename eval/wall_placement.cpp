#include "eval/wall_placement.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/geometry/pose4dof.hpp"

namespace mvp::eval {
namespace {

std::optional<SE3> poseNear(const std::vector<StampedPose>& poses, double t, double max_dt_s) {
  const auto after = std::lower_bound(poses.begin(), poses.end(), t,
                                      [](const StampedPose& p, double stamp) { return p.t < stamp; });
  const StampedPose* best = nullptr;
  if (after != poses.end()) best = &*after;
  if (after != poses.begin() && (!best || t - std::prev(after)->t < best->t - t)) best = &*std::prev(after);
  if (!best || std::abs(best->t - t) > max_dt_s) return std::nullopt;
  return best->pose;
}

}  // namespace

PlacedWalls placeAtReferenceKeyframes(const std::vector<Wall>& detected, const std::vector<StampedPose>& reference,
                                      const std::vector<StampedPose>& estimate, double max_dt_s) {
  PlacedWalls out;
  out.walls = detected;
  for (Wall& wall : out.walls) {
    const std::optional<SE3> estimated =
        wall.reference_stamp_s ? poseNear(estimate, *wall.reference_stamp_s, max_dt_s) : std::nullopt;
    const std::optional<SE3> truth =
        wall.reference_stamp_s ? poseNear(reference, *wall.reference_stamp_s, max_dt_s) : std::nullopt;
    if (!estimated || !truth) {
      ++out.not_placed;
      continue;
    }
    // Walls are vertical: only the yaw and the horizontal shift that take the estimate onto the truth.
    const Eigen::Matrix3d R_delta = truth->rotation() * estimated->rotation().transpose();
    const Eigen::Matrix2d R = rotationFromYaw(yawOf(R_delta)).topLeftCorner<2, 2>();
    const Eigen::Vector2d t = truth->translation().head<2>() - R * estimated->translation().head<2>();
    wall.face.p0 = R * wall.face.p0 + t;
    wall.face.p1 = R * wall.face.p1 + t;
    wall.face.normal = R * wall.face.normal;
    ++out.placed;
  }
  return out;
}

}  // namespace mvp::eval
