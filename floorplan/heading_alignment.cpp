#include "floorplan/heading_alignment.hpp"

#include <cmath>

namespace mvp {
namespace {

double azimuth(const Eigen::Vector2d& n) { return std::atan2(n.y(), n.x()); }
double wrapped(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

std::optional<HeadingAlignment> alignHeading(const std::vector<WallFace>& faces, const std::vector<WallDirection>& walls,
                                             const HeadingAlignmentParams& params) {
  double total = 0.0;
  for (const WallDirection& w : walls) total += w.length_m;
  if (total < params.min_wall_length_m || faces.empty()) return std::nullopt;

  // Score of a turn: walls and faces, length-weighted, under a Gaussian kernel of their angle after it.
  // A grid a tenth of the kernel wide over the searched range; faces farther than the range plus four
  // kernels from every wall cannot contribute and are skipped.
  const double reach = params.max_offset_rad + 4.0 * params.kernel_rad;
  struct Pair { double angle, weight; };
  std::vector<Pair> pairs;
  for (const WallDirection& w : walls) {
    for (const WallFace& f : faces) {
      const double d = wrapped(azimuth(f.normal) - azimuth(w.normal));
      if (std::abs(d) <= reach) pairs.push_back({d, w.length_m * f.length()});
    }
  }
  if (pairs.empty()) return std::nullopt;
  const double step = 0.1 * params.kernel_rad;
  const int n = static_cast<int>(std::ceil(params.max_offset_rad / step));
  double best_score = -1.0, best = 0.0;
  for (int i = -n; i <= n; ++i) {
    const double turn = i * step;
    double score = 0.0;
    for (const Pair& p : pairs) {
      const double r = (p.angle - turn) / params.kernel_rad;
      score += p.weight * std::exp(-0.5 * r * r);
    }
    if (score > best_score) best_score = score, best = turn;
  }

  // A best turn at the end of the range is no peak: the walls' turn may lie beyond what was searched.
  if (std::abs(best) >= n * step - 0.5 * step) return std::nullopt;

  HeadingAlignment result{best, 0.0, total};
  for (const WallDirection& w : walls) {
    for (const WallFace& f : faces) {
      if (std::abs(wrapped(azimuth(f.normal) - azimuth(w.normal) - best)) <= params.agreement_rad) {
        result.agreement += w.length_m / total;
        break;
      }
    }
  }
  if (result.agreement < params.min_agreement) return std::nullopt;
  return result;
}

}  // namespace mvp
