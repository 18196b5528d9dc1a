#include "sim/site_model.hpp"

#include <cmath>

namespace mvp::sim {

void SiteModel::addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d, const TriangleTag& tag) {
  const int base = static_cast<int>(vertices.size());
  for (const Eigen::Vector3d* v : {&a, &b, &c, &d}) vertices.push_back(v->cast<float>());
  triangles.emplace_back(base, base + 1, base + 2);
  triangles.emplace_back(base, base + 2, base + 3);
  tags.push_back(tag);
  tags.push_back(tag);
}

void SiteModel::addBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw, const TriangleTag& tag) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  auto corner = [&](int ix, int iy, int iz) {
    const double x = (ix ? 1 : -1) * half.x();
    const double y = (iy ? 1 : -1) * half.y();
    return Eigen::Vector3d(centre.x() + c * x - s * y, centre.y() + s * x + c * y, centre.z() + (iz ? 1 : -1) * half.z());
  };
  addQuad(corner(0, 0, 0), corner(1, 0, 0), corner(1, 0, 1), corner(0, 0, 1), tag);
  addQuad(corner(1, 0, 0), corner(1, 1, 0), corner(1, 1, 1), corner(1, 0, 1), tag);
  addQuad(corner(1, 1, 0), corner(0, 1, 0), corner(0, 1, 1), corner(1, 1, 1), tag);
  addQuad(corner(0, 1, 0), corner(0, 0, 0), corner(0, 0, 1), corner(0, 1, 1), tag);
  addQuad(corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1), tag);
  addQuad(corner(0, 0, 0), corner(0, 1, 0), corner(1, 1, 0), corner(1, 0, 0), tag);
}

}  // namespace mvp::sim
