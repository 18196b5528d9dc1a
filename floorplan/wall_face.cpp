#include "floorplan/wall_face.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace mvp {

std::string toString(WallClass wall_class) {
  switch (wall_class) {
    case WallClass::Exterior: return "exterior";
    case WallClass::Interior: return "interior";
    case WallClass::Column: return "column";
  }
  return "interior";
}

WallClass wallClassFromString(const std::string& text, const std::string& source) {
  if (text == "exterior") return WallClass::Exterior;
  if (text == "interior") return WallClass::Interior;
  if (text == "column") return WallClass::Column;
  throw Error(source, "class", "unknown wall class '" + text + "' (expected exterior, interior or column)");
}

double WallFace::distanceToSegment(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p1 - p0;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return (p - p0).norm();
  const double t = std::clamp((p - p0).dot(d) / len2, 0.0, 1.0);
  return (p - (p0 + t * d)).norm();
}

double totalLength(const std::vector<WallFace>& faces) {
  double sum = 0.0;
  for (const auto& face : faces) sum += face.length();
  return sum;
}

}  // namespace mvp
