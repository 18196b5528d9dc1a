#include "floorplan/canonicalize.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {
namespace {

double normalAngle(const WallFace& face) { return std::atan2(face.normal.y(), face.normal.x()); }

double angleGap(double a, double b) {
  double d = std::abs(a - b);
  return d > M_PI ? 2.0 * M_PI - d : d;
}

// Merges `other` into `face` when they are spans of one face; returns whether it did.
bool tryMerge(WallFace& face, const WallFace& other, const CanonicalizeOptions& options) {
  const Eigen::Vector2d dir = face.direction();
  if (std::abs(face.signedDistance(other.p0)) > options.merge_offset_m ||
      std::abs(face.signedDistance(other.p1)) > options.merge_offset_m) {
    return false;
  }
  const double len = face.length();
  const double a = (other.p0 - face.p0).dot(dir);
  const double b = (other.p1 - face.p0).dot(dir);
  const double lo = std::min(a, b), hi = std::max(a, b);
  if (lo > len + options.merge_gap_m || hi < -options.merge_gap_m) return false;
  // Keep the longer span's line (the better-supported fit); extend it over the union of both spans.
  const bool other_longer = other.length() > len;
  const WallFace& line = other_longer ? other : face;
  const Eigen::Vector2d line_dir = line.direction();
  double t_min = 0.0, t_max = 0.0;
  bool first = true;
  for (const Eigen::Vector2d& p : {face.p0, face.p1, other.p0, other.p1}) {
    const double t = (p - line.p0).dot(line_dir);
    t_min = first ? t : std::min(t_min, t);
    t_max = first ? t : std::max(t_max, t);
    first = false;
  }
  const WallClass merged = mergedClass(face.wall_class, other.wall_class);
  const Eigen::Vector2d base = line.p0, normal = line.normal;
  face.p0 = base + t_min * line_dir;
  face.p1 = base + t_max * line_dir;
  face.normal = normal;
  face.wall_class = merged;
  return true;
}

}  // namespace

WallClass mergedClass(WallClass a, WallClass b) {
  if (a == WallClass::Exterior || b == WallClass::Exterior) return WallClass::Exterior;
  if (a == WallClass::Interior || b == WallClass::Interior) return WallClass::Interior;
  return WallClass::Column;
}

std::vector<WallFace> canonicalizeFaces(std::vector<WallFace> faces, const CanonicalizeOptions& options) {
  // Orient each face so that p0 -> p1 turns clockwise onto the normal (normal = left-hand perpendicular
  // rotated): a fixed convention makes identical faces compare equal and output deterministic.
  for (auto& face : faces) {
    face.normal.normalize();
    const Eigen::Vector2d d = face.p1 - face.p0;
    if (d.x() * face.normal.y() - d.y() * face.normal.x() < 0.0) std::swap(face.p0, face.p1);
  }
  faces.erase(std::remove_if(faces.begin(), faces.end(), [](const WallFace& f) { return f.length() < 1e-6; }),
              faces.end());
  std::sort(faces.begin(), faces.end(), [](const WallFace& a, const WallFace& b) { return normalAngle(a) < normalAngle(b); });

  const double max_angle = options.merge_angle_deg * M_PI / 180.0;
  std::vector<double> angle(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) angle[i] = normalAngle(faces[i]);
  const std::size_t n = faces.size();
  std::vector<bool> alive(n, true);
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!alive[i]) continue;
      // Sorted by angle: only neighbours within max_angle either way (wrapping at +-pi) can be parallel.
      for (int dir : {+1, -1}) {
        for (std::size_t step = 1; step < n; ++step) {
          const std::size_t j = dir > 0 ? (i + step) % n : (i + n - step) % n;
          if (j == i || angleGap(angle[i], angle[j]) > max_angle) break;
          if (!alive[j]) continue;
          if (tryMerge(faces[i], faces[j], options)) {
            alive[j] = false;
            angle[i] = normalAngle(faces[i]);
            changed = true;
          }
        }
      }
    }
  }
  std::vector<WallFace> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (alive[i] && faces[i].length() >= options.min_face_length_m) out.push_back(faces[i]);
  }
  std::sort(out.begin(), out.end(), [](const WallFace& a, const WallFace& b) {
    if (a.wall_class != b.wall_class) return a.wall_class < b.wall_class;
    if (std::abs(a.p0.y() - b.p0.y()) > 1e-9) return a.p0.y() < b.p0.y();
    return a.p0.x() < b.p0.x();
  });
  for (std::size_t i = 0; i < out.size(); ++i) out[i].id = static_cast<int>(i);
  return out;
}

}  // namespace mvp
