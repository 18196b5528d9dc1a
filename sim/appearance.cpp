#include "sim/appearance.hpp"

#include <algorithm>
#include <cmath>

#include "sim/procedural_noise.hpp"

namespace mvp::sim {
namespace {

// Distance of v to the nearest multiple of `period`.
double gridDistance(double v, double period) {
  const double m = v - period * std::floor(v / period);
  return std::min(m, period - m);
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

SiteAppearance::SiteAppearance(const AppearanceParams& params, std::uint64_t seed, double floor_z, double ceiling_z,
                               const Eigen::AlignedBox2d& extent)
    : params_(params), seed_(mix64(seed ^ 0xa99ea7a9ULL)), floor_z_(floor_z), ceiling_z_(ceiling_z) {
  const Eigen::Vector2d margin(2.0, 2.0);
  const Eigen::Vector2d lo = extent.min() - margin;
  const Eigen::Vector2d hi = extent.max() + margin;
  area_origin_ = lo;
  area_columns_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / kAreaCell)) + 2;
  area_rows_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / kAreaCell)) + 2;
  area_.resize(static_cast<std::size_t>(area_columns_) * area_rows_);
  for (int r = 0; r < area_rows_; ++r) {
    for (int c = 0; c < area_columns_; ++c) {
      const double x = lo.x() + c * kAreaCell;
      const double y = lo.y() + r * kAreaCell;
      area_[static_cast<std::size_t>(r) * area_columns_ + c] = static_cast<float>(
          1.0 + params_.lighting_variation * (2.0 * fbm2(seed_ + 31, x / 9.0, y / 9.0, 2) - 1.0));
    }
  }
  lamp_origin_ = {static_cast<std::int64_t>(std::floor(lo.x() / lampSpacingX())),
                  static_cast<std::int64_t>(std::floor(lo.y() / lampSpacingY()))};
  lamp_columns_ = static_cast<std::int64_t>(std::ceil(hi.x() / lampSpacingX())) - lamp_origin_.x() + 2;
  const std::int64_t lamp_rows = static_cast<std::int64_t>(std::ceil(hi.y() / lampSpacingY())) - lamp_origin_.y() + 2;
  lamp_on_.resize(static_cast<std::size_t>(lamp_columns_ * lamp_rows));
  for (std::int64_t r = 0; r < lamp_rows; ++r) {
    for (std::int64_t c = 0; c < lamp_columns_; ++c) {
      lamp_on_[static_cast<std::size_t>(r * lamp_columns_ + c)] =
          unit(hash3(seed_ + 21, lamp_origin_.x() + c, lamp_origin_.y() + r, 3)) >= 0.3;
    }
  }
}

// Bare concrete: mottled at several scales, with rare pores and darker patches.
double SiteAppearance::concrete(double s, double t, std::uint64_t seed, double base, double footprint) const {
  const double k = params_.texture_contrast;
  double v = base;
  v += k * 0.10 * (filteredFbm2(seed, s * 0.7, t * 0.7, 3, 0.7 * footprint) - 0.5);
  v += k * 0.06 * (filteredFbm2(seed + 1, s * 6.0, t * 6.0, 2, 6.0 * footprint) - 0.5);
  v += k * 0.05 * (filteredFbm2(seed + 2, s * 40.0, t * 40.0, 1, 40.0 * footprint) - 0.5);
  // Pores and small blemishes: sparse dark dots.
  const double ps = s * 12.0;
  const double pt = t * 12.0;
  const std::uint64_t cell = hash3(seed + 3, static_cast<std::int64_t>(std::floor(ps)),
                                   static_cast<std::int64_t>(std::floor(pt)), 0);
  if (unit(cell) < 0.06) {
    const double cx = std::floor(ps) + 0.2 + 0.6 * unit(mix64(cell));
    const double cy = std::floor(pt) + 0.2 + 0.6 * unit(mix64(cell + 1));
    const double d = std::sqrt((ps - cx) * (ps - cx) + (pt - cy) * (pt - cy));
    v -= k * 0.18 * (1.0 - smoothstep(0.05, 0.15, d));
  }
  return v;
}

double SiteAppearance::albedo(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const TriangleTag& tag,
                              double footprint) const {
  const bool vertical = std::abs(n.z()) < 0.7;
  const double s = vertical ? -n.y() * p.x() + n.x() * p.y() : p.x();
  const double t = vertical ? p.z() : p.y();
  const double k = params_.texture_contrast;
  const std::uint64_t mseed = seed_ ^ (static_cast<std::uint64_t>(tag.material) * 0x100000001b3ULL);
  switch (tag.surface) {
    case Surface::Wall: {
      if (tag.material % 3 == 0) {
        // Drywall / plasterboard: bright, nearly textureless, taped board joints every 1.25 m, sparse marks.
        double v = 0.72 + k * 0.03 * (filteredFbm2(mseed, s * 0.5, t * 0.5, 2, 0.5 * footprint) - 0.5);
        v += k * 0.05 * (1.0 - smoothstep(0.02, 0.06, gridDistance(s, 1.25)));
        const std::uint64_t mark = hash3(mseed + 9, static_cast<std::int64_t>(std::floor(s / 1.7)),
                                         static_cast<std::int64_t>(std::floor(t / 1.1)), 1);
        if (unit(mark) < 0.12) {
          // A pencil/spray line of the trades: a short dark stroke.
          const double y0 = std::floor(t / 1.1) * 1.1 + 0.2 + 0.7 * unit(mix64(mark));
          const double x0 = std::floor(s / 1.7) * 1.7 + 0.3 * unit(mix64(mark + 2));
          if (std::abs(t - y0) < 0.006 && s > x0 && s < x0 + 0.3 + 0.8 * unit(mix64(mark + 3))) v -= k * 0.35;
        }
        return v;
      }
      // Cast-in-place concrete: formwork panel seams (2.4 x 1.2 m) and tie holes.
      double v = concrete(s, t, mseed, 0.50 + 0.08 * unit(mseed), footprint);
      const double seam = std::min(gridDistance(s, 2.4), gridDistance(t - floor_z_, 1.2));
      v -= k * 0.10 * (1.0 - smoothstep(0.004, 0.012, seam));
      const double hx = gridDistance(s - 0.3, 0.6);
      const double hy = gridDistance(t - floor_z_ - 0.3, 0.6);
      v -= k * 0.25 * (1.0 - smoothstep(0.008, 0.016, std::sqrt(hx * hx + hy * hy)));
      // Darker, damp band near the floor.
      v -= 0.08 * (1.0 - smoothstep(floor_z_, floor_z_ + 0.25, t));
      return v;
    }
    case Surface::Column: {
      double v = concrete(s, t, mseed, 0.55, footprint);
      v -= k * 0.12 * (1.0 - smoothstep(0.003, 0.01, gridDistance(s, 0.2)));  // board formwork
      return v;
    }
    case Surface::Floor: {
      // Dusty slab with large stains, puddles and debris.
      double v = concrete(s, t, mseed + 5, 0.40, footprint);
      v += k * 0.12 * (filteredFbm2(mseed + 6, s * 0.25, t * 0.25, 3, 0.25 * footprint) - 0.5);
      const double wet = filteredFbm2(mseed + 7, s * 0.3, t * 0.3, 3, 0.3 * footprint);
      v *= 1.0 - 0.25 * smoothstep(0.66, 0.76, wet);  // damp patches and puddles, soft-edged
      // Debris: small chips and offcuts, a few centimetres across.
      const std::uint64_t debris = hash3(mseed + 8, static_cast<std::int64_t>(std::floor(s * 8)),
                                         static_cast<std::int64_t>(std::floor(t * 8)), 2);
      if (unit(debris) < 0.05) {
        const double cx = std::floor(s * 8) + 0.5;
        const double cy = std::floor(t * 8) + 0.5;
        if (std::sqrt((s * 8 - cx) * (s * 8 - cx) + (t * 8 - cy) * (t * 8 - cy)) < 0.15 + 0.25 * unit(mix64(debris + 1))) v += k * (unit(mix64(debris)) - 0.4) * 0.5;
      }
      return v;
    }
    case Surface::Ceiling: {
      // Slab soffit: plywood formwork boards (2.0 x 0.5 m) imprinted into the concrete.
      double v = concrete(s, t, mseed + 11, 0.55, footprint);
      const double seam = std::min(gridDistance(s, 2.0), gridDistance(t, 0.5));
      v -= k * 0.12 * (1.0 - smoothstep(0.004, 0.01, seam));
      return v;
    }
    case Surface::Clutter: {
      // Timber, boards, boxes: stripes along one direction, strong per-object albedo.
      const double base = 0.3 + 0.45 * unit(mseed);
      const double u = vertical ? t : s;
      double v = base + k * 0.10 * (filteredFbm2(mseed, u * 25.0, (vertical ? s : t) * 1.5, 2, 25.0 * footprint) - 0.5);
      v -= k * 0.12 * (1.0 - smoothstep(0.005, 0.012, gridDistance(u, 0.1 + 0.1 * unit(mix64(mseed)))));
      return v;
    }
    case Surface::Prop: {
      // Painted steel shoring props: coloured (grey in 8 bit) with a bright threaded section.
      const double base = 0.35 + 0.3 * unit(mseed);
      return base + (std::fmod(std::abs(p.z()) * 1.0, 1.0) < 0.1 ? 0.25 : 0.0);
    }
    case Surface::Scaffold:
      return 0.55 + 0.1 * valueNoise2(mseed, p.z() * 3, s * 3);
    case Surface::Pipe:
      return 0.65 + 0.08 * valueNoise2(mseed, s * 2, t * 2);
    case Surface::Lamp:
      return 1.0;
  }
  return 0.5;
}

double SiteAppearance::lighting(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const {
  // Strip lights on a grid under the ceiling: inverse-square falloff from the nearest few lamps.
  const double sx = lampSpacingX();
  const double sy = lampSpacingY();
  const double lz = ceiling_z_ - 0.1;
  double direct = 0;
  const double gx = std::floor(p.x() / sx);
  const double gy = std::floor(p.y() / sy);
  for (int dx = 0; dx <= 1; ++dx) {
    for (int dy = 0; dy <= 1; ++dy) {
      if (!lampOn(static_cast<std::int64_t>(gx) + dx, static_cast<std::int64_t>(gy) + dy)) continue;
      const Eigen::Vector3d to = Eigen::Vector3d((gx + dx) * sx, (gy + dy) * sy, lz) - p;
      const double d2 = std::max(1.2, to.squaredNorm());
      const double cosine = std::max(0.0, n.dot(to) / std::sqrt(d2));
      direct += 1.6 * cosine / d2;
    }
  }
  // Ambient from windows and bounce light; floors get more than the ceiling.
  const double ambient = 0.30 + 0.10 * n.z();
  return areaBrightness(p.x(), p.y()) * (ambient + std::min(direct, 1.2));
}

// Some lamps are off (not yet installed or broken): patchy lighting.
bool SiteAppearance::lampOn(std::int64_t ix, std::int64_t iy) const {
  const std::int64_t cx = ix - lamp_origin_.x();
  const std::int64_t cy = iy - lamp_origin_.y();
  if (cx >= 0 && cy >= 0 && cx < lamp_columns_ && cy < static_cast<std::int64_t>(lamp_on_.size()) / lamp_columns_) {
    return lamp_on_[static_cast<std::size_t>(cy * lamp_columns_ + cx)] != 0;
  }
  return unit(hash3(seed_ + 21, ix, iy, 3)) >= 0.3;
}

// Brightness varies between areas of the site (daylight near the facade, dark cores): a field on the
// 9 m scale, so it is tabulated every 0.25 m over the site and interpolated bilinearly.
double SiteAppearance::areaBrightness(double x, double y) const {
  const double gx = std::clamp((x - area_origin_.x()) / kAreaCell, 0.0, area_columns_ - 1.001);
  const double gy = std::clamp((y - area_origin_.y()) / kAreaCell, 0.0, area_rows_ - 1.001);
  const auto ix = static_cast<int>(gx);
  const auto iy = static_cast<int>(gy);
  const double tx = gx - ix;
  const double ty = gy - iy;
  const float* row0 = &area_[static_cast<std::size_t>(iy) * area_columns_ + ix];
  const float* row1 = row0 + area_columns_;
  const double a = row0[0] + tx * (row0[1] - row0[0]);
  const double b = row1[0] + tx * (row1[1] - row1[0]);
  return a + ty * (b - a);
}

float SiteAppearance::exterior(const Eigen::Vector3d& direction) const {
  return static_cast<float>(2.4 + 0.8 * std::max(0.0, direction.z()));
}

float SiteAppearance::radiance(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const TriangleTag& tag,
                               double footprint) const {
  if (tag.surface == Surface::Lamp) return 1.6f;
  return static_cast<float>(std::max(0.0, albedo(p, n, tag, footprint)) * lighting(p, n));
}

}  // namespace mvp::sim
