#pragma once
// Triangulation of one point from two bearings with the checks a new map point must pass. Works on unit
// rays, so cheirality means "in front along the ray" (positive depth), not z > 0: a point 100 degrees
// off-axis has z < 0 and is perfectly valid.
#include <Eigen/Core>
#include <optional>

#include "core/geometry/se3.hpp"

namespace mvp {

struct TriangulationChecks {
  double min_parallax_rad = 0.0;   // angle between the two rays at the point
  double max_ray_error_rad = 0.0;  // angle between each bearing and the ray to the triangulated point
};

struct TriangulatedPoint {
  Eigen::Vector3d p_a;   // in frame a
  double parallax_rad;
};

// Midpoint of the closest approach of ray f_a from a's centre and ray f_b from b's centre, with T_a_b
// the pose of b in a. Nullopt when the rays are parallel, the point is behind either centre, or a
// check fails.
std::optional<TriangulatedPoint> triangulateBearings(const Eigen::Vector3d& f_a, const Eigen::Vector3d& f_b,
                                                     const SE3& T_a_b, const TriangulationChecks& checks);

}  // namespace mvp
