#include "eval/wall_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mvp::eval {
namespace {

Eigen::Vector2d direction(const Segment2& s) { return (s.p1 - s.p0).normalized(); }

double signedDistance(const Eigen::Vector2d& p, const Segment2& line) {
  const Eigen::Vector2d d = direction(line);
  const Eigen::Vector2d r = p - line.p0;
  return d.x() * r.y() - d.y() * r.x();
}

}  // namespace

double lineAngleDeg(const Segment2& a, const Segment2& b) {
  const double cosine = std::min(1.0, std::abs(direction(a).dot(direction(b))));
  return std::acos(cosine) * 180.0 / std::numbers::pi;
}

double meanDistanceToLine(const Segment2& segment, const Segment2& line) {
  // The signed distance is linear along the segment, so its absolute mean has a closed form; when the
  // segment crosses the line it is the two triangles' area over the length.
  const double d0 = signedDistance(segment.p0, line);
  const double d1 = signedDistance(segment.p1, line);
  if (d0 * d1 >= 0.0) return 0.5 * (std::abs(d0) + std::abs(d1));
  return 0.5 * (d0 * d0 + d1 * d1) / (std::abs(d0) + std::abs(d1));
}

double overlapLength(const Segment2& segment, const Segment2& line) {
  const Eigen::Vector2d d = direction(line);
  const double s0 = d.dot(segment.p0 - line.p0);
  const double s1 = d.dot(segment.p1 - line.p0);
  const double low = std::max(std::min(s0, s1), 0.0);
  const double high = std::min(std::max(s0, s1), line.length());
  return std::max(0.0, high - low);
}

double signedLineAngleDeg(const Segment2& segment, const Segment2& line) {
  const Eigen::Vector2d a = direction(line);
  const Eigen::Vector2d b = direction(segment);
  double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)) * 180.0 / std::numbers::pi;
  if (angle > 90.0) angle -= 180.0;
  if (angle <= -90.0) angle += 180.0;
  return angle;
}

double meanOffsetAlong(const Segment2& segment, const Segment2& line, const Eigen::Vector2d& normal) {
  // Linear along the segment: the mean is the endpoints' mean.
  return 0.5 * normal.dot(segment.p0 + segment.p1 - 2.0 * line.p0);
}

double distanceToSegment(const Eigen::Vector2d& p, const Segment2& segment) {
  const Eigen::Vector2d v = segment.p1 - segment.p0;
  const double length_squared = v.squaredNorm();
  const double s = length_squared > 0.0 ? std::clamp(v.dot(p - segment.p0) / length_squared, 0.0, 1.0) : 0.0;
  return (segment.p0 + s * v - p).norm();
}

}  // namespace mvp::eval
