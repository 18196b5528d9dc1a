#include "floorplan/cavity_faces.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mvp {

double cavityFraction(const WallFace& face, const std::vector<WallFace>& faces, double width_m) {
  const double length = face.length();
  if (length <= 0.0) return 0.0;
  const double anti_parallel = -std::cos(10.0 * M_PI / 180.0);
  const Eigen::Vector2d dir = face.direction();
  std::vector<std::pair<double, double>> covered;  // intervals along the face, metres from p0
  for (const WallFace& other : faces) {
    if (other.normal.dot(face.normal) > anti_parallel) continue;
    const double depth = face.signedDistance(other.midpoint());
    if (depth <= 0.0 || depth > width_m) continue;
    const double a = (other.p0 - face.p0).dot(dir), b = (other.p1 - face.p0).dot(dir);
    const double lo = std::max(0.0, std::min(a, b)), hi = std::min(length, std::max(a, b));
    if (hi > lo) covered.emplace_back(lo, hi);
  }
  std::sort(covered.begin(), covered.end());
  double total = 0.0, end = 0.0;
  for (const auto& [lo, hi] : covered) {
    if (hi <= end) continue;
    total += hi - std::max(lo, end);
    end = hi;
  }
  return total / length;
}

std::vector<WallFace> withoutCavityFaces(const std::vector<WallFace>& faces, double width_m) {
  if (width_m <= 0.0) return faces;
  std::vector<WallFace> kept;
  for (const WallFace& face : faces) {
    if (face.wall_class != WallClass::Exterior || cavityFraction(face, faces, width_m) < 0.5) kept.push_back(face);
  }
  return kept;
}

}  // namespace mvp
