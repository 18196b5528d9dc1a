#pragma once
// Counter-based random numbers and lattice noise for textures and per-pixel sensor noise. Every value
// is a pure function of (seed, coordinates), so images do not depend on thread scheduling or pixel order.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mvp::sim {

inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// One finalizer over a linear combination with large odd constants: cheap enough for several lattice
// lookups per pixel, and well mixed for textures and noise.
inline std::uint64_t hash3(std::uint64_t seed, std::int64_t a, std::int64_t b, std::int64_t c) {
  return mix64(seed ^ (static_cast<std::uint64_t>(a) * 0x9e3779b97f4a7c15ULL) ^
               (static_cast<std::uint64_t>(b) * 0xc2b2ae3d27d4eb4fULL) ^
               (static_cast<std::uint64_t>(c) * 0x165667b19e3779f9ULL));
}

// Uniform in [0, 1).
inline double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0); }

// Approximately standard normal from one hash: the sum of its four 16-bit fields (Irwin-Hall, n = 4),
// rescaled. Cheap, deterministic, good enough for sensor noise.
inline double gaussianFromHash(std::uint64_t h) {
  const double s = static_cast<double>((h & 0xffff) + ((h >> 16) & 0xffff) + ((h >> 32) & 0xffff) + (h >> 48));
  return (s * (1.0 / 65536.0) - 2.0) * 1.7320508075688772;
}

// The value of lattice point (ix, iy) in [0, 1): a single multiply-xorshift round, cheaper than hash3
// and well enough mixed for texture (several lattice lookups per pixel and octave).
inline double latticeValue(std::uint64_t seed, std::int64_t ix, std::int64_t iy) {
  std::uint64_t h = seed ^ (static_cast<std::uint64_t>(ix) * 0x9e3779b97f4a7c15ULL) ^
                    (static_cast<std::uint64_t>(iy) * 0xc2b2ae3d27d4eb4fULL);
  h ^= h >> 32;
  h *= 0xd6e8feb86659fd93ULL;
  h ^= h >> 29;
  return unit(h);
}

// Smooth value noise in [0, 1) on a unit lattice.
inline double valueNoise2(std::uint64_t seed, double x, double y) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const double tx = x - fx;
  const double ty = y - fy;
  const double sx = tx * tx * (3 - 2 * tx);
  const double sy = ty * ty * (3 - 2 * ty);
  const double v00 = latticeValue(seed, ix, iy);
  const double v10 = latticeValue(seed, ix + 1, iy);
  const double v01 = latticeValue(seed, ix, iy + 1);
  const double v11 = latticeValue(seed, ix + 1, iy + 1);
  return (v00 + (v10 - v00) * sx) + ((v01 + (v11 - v01) * sx) - (v00 + (v10 - v00) * sx)) * sy;
}

// Fractal sum of `octaves` value-noise layers, in [0, 1).
inline double fbm2(std::uint64_t seed, double x, double y, int octaves) {
  double sum = 0;
  double amplitude = 0.5;
  double norm = 0;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * valueNoise2(seed + static_cast<std::uint64_t>(o) * 7919, x, y);
    norm += amplitude;
    x *= 2.03;
    y *= 2.03;
    amplitude *= 0.5;
  }
  return sum / norm;
}

// fbm2 limited by the footprint of a pixel: `cycles_per_pixel` is the first octave's frequency times the
// pixel footprint. Octaves finer than a quarter cycle per pixel fade to their mean (they would alias into
// noise) and those beyond half a cycle are not evaluated at all.
inline double filteredFbm2(std::uint64_t seed, double x, double y, int octaves, double cycles_per_pixel) {
  double sum = 0;
  double amplitude = 0.5;
  double norm = 0;
  for (int o = 0; o < octaves; ++o) {
    const double fade = std::clamp(2.0 - 4.0 * cycles_per_pixel, 0.0, 1.0);
    norm += amplitude;
    sum += amplitude * (fade > 0 ? 0.5 + fade * (valueNoise2(seed + static_cast<std::uint64_t>(o) * 7919, x, y) - 0.5)
                                 : 0.5);
    x *= 2.03;
    y *= 2.03;
    cycles_per_pixel *= 2.03;
    amplitude *= 0.5;
  }
  return sum / norm;
}

}  // namespace mvp::sim
