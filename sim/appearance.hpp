#pragma once
// Site-like surface appearance: albedo of bare concrete, drywall, formwork-marked slabs, dusty floors,
// timber and cardboard stacks and metal props, as pure functions of the 3D point, plus the lighting of
// strip lights and area-to-area brightness changes. Values are linear radiance in [0, ~1.5].
#include <Eigen/Core>
#include <cstdint>

#include "sim/scenario.hpp"
#include "sim/site_model.hpp"

namespace mvp::sim {

class SiteAppearance {
 public:
  SiteAppearance(const AppearanceParams& params, std::uint64_t seed, double floor_z, double ceiling_z);

  // Radiance seen at world point `p` on a surface with unit normal `n` (facing the camera) and `tag`.
  float radiance(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const TriangleTag& tag) const;

  // Ceiling strip-light layout shared with the geometry (lamps are boxes at these positions).
  double lampSpacingX() const { return 3.6; }
  double lampSpacingY() const { return 2.4; }

 private:
  double albedo(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const TriangleTag& tag) const;
  double lighting(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const;
  double concrete(double s, double t, std::uint64_t seed, double base) const;

  AppearanceParams params_;
  std::uint64_t seed_;
  double floor_z_;
  double ceiling_z_;
};

}  // namespace mvp::sim
