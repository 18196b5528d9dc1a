#include "frontend/geometry/bearing_triangulation.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {
namespace {

double angleBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

std::optional<TriangulatedPoint> triangulateBearings(const Eigen::Vector3d& f_a, const Eigen::Vector3d& f_b,
                                                     const SE3& T_a_b, const TriangulationChecks& checks) {
  const Eigen::Vector3d& t = T_a_b.translation();
  const Eigen::Vector3d g = T_a_b.rotation() * f_b;  // ray b in frame a
  // Depths (da, db) minimising |da f_a - (t + db g)|^2.
  Eigen::Matrix2d A;
  A << f_a.dot(f_a), -f_a.dot(g), -f_a.dot(g), g.dot(g);
  const Eigen::Vector2d rhs(f_a.dot(t), -g.dot(t));
  const double det = A.determinant();
  if (std::abs(det) < 1e-12 * A.norm() * A.norm()) return std::nullopt;
  const Eigen::Vector2d depths = A.inverse() * rhs;
  if (depths.x() <= 0.0 || depths.y() <= 0.0) return std::nullopt;
  const Eigen::Vector3d p = 0.5 * (depths.x() * f_a + t + depths.y() * g);
  const double parallax = angleBetween(p, p - t);
  if (parallax < checks.min_parallax_rad) return std::nullopt;
  if (checks.max_ray_error_rad > 0.0 &&
      std::max(angleBetween(f_a, p), angleBetween(g, p - t)) > checks.max_ray_error_rad) {
    return std::nullopt;
  }
  return TriangulatedPoint{p, parallax};
}

}  // namespace mvp
