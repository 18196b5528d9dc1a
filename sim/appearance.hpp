#pragma once
// Site-like surface appearance: albedo of bare concrete, drywall, formwork-marked slabs, dusty floors,
// timber and cardboard stacks and metal props, as pure functions of the 3D point, plus the lighting of
// strip lights and area-to-area brightness changes. Values are linear radiance in [0, ~1.5].
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/site_model.hpp"

namespace mvp::sim {

class SiteAppearance {
 public:
  // `extent`: the site's plan extent (the lighting fields are tabulated over it).
  SiteAppearance(const AppearanceParams& params, std::uint64_t seed, double floor_z, double ceiling_z,
                 const Eigen::AlignedBox2d& extent);

  // Radiance seen at world point `p` on a surface with unit normal `n` (facing the camera) and `tag`;
  // `footprint` is the pixel's size on the surface (m), which limits the texture detail.
  float radiance(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const TriangleTag& tag, double footprint) const;
  // Daylight seen along world `direction` through a facade opening: several times the indoor radiance,
  // so it saturates as the windows do in the real frames, a little brighter towards the sky.
  float exterior(const Eigen::Vector3d& direction) const;


  // Ceiling strip-light layout shared with the geometry (lamps are boxes at these positions).
  double lampSpacingX() const { return 3.6; }
  double lampSpacingY() const { return 2.4; }

 private:
  static constexpr double kAreaCell = 0.25;

  double albedo(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const TriangleTag& tag, double footprint) const;
  double lighting(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const;
  double areaBrightness(double x, double y) const;
  bool lampOn(std::int64_t ix, std::int64_t iy) const;  // the strip light of lamp-grid cell (ix, iy)
  double concrete(double s, double t, std::uint64_t seed, double base, double footprint) const;

  AppearanceParams params_;
  std::uint64_t seed_;
  double floor_z_;
  double ceiling_z_;
  Eigen::Vector2d area_origin_;
  int area_columns_ = 0;
  int area_rows_ = 0;
  std::vector<float> area_;                  // area brightness, row-major from area_origin_
  Eigen::Matrix<std::int64_t, 2, 1> lamp_origin_;
  std::int64_t lamp_columns_ = 0;
  std::vector<std::uint8_t> lamp_on_;        // per lamp-grid cell from lamp_origin_
};

}  // namespace mvp::sim
