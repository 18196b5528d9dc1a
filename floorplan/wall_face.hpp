#pragma once
// A canonical wall face of a floor plan: one side of a wall, as a 2D segment in the plan frame with the
// unit normal pointing into the free space a camera can stand in, and the wall's class.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mvp {

enum class WallClass { Exterior, Interior, Column };

// "exterior" | "interior" | "column" (the faces.json spelling).
std::string toString(WallClass wall_class);
// Inverse of toString; throws mvp::Error naming `source` on any other spelling.
WallClass wallClassFromString(const std::string& text, const std::string& source);

struct WallFace {
  int id = 0;
  WallClass wall_class = WallClass::Interior;
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();  // plan metres
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();  // unit, into free space

  double length() const { return (p1 - p0).norm(); }
  Eigen::Vector2d direction() const { return (p1 - p0).normalized(); }
  Eigen::Vector2d midpoint() const { return 0.5 * (p0 + p1); }
  // Signed distance of `p` from the face's line, positive on the free (normal) side.
  double signedDistance(const Eigen::Vector2d& p) const { return normal.dot(p - p0); }
  // Euclidean distance from `p` to the segment.
  double distanceToSegment(const Eigen::Vector2d& p) const;
};

double totalLength(const std::vector<WallFace>& faces);

}  // namespace mvp
