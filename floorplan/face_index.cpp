#include "floorplan/face_index.hpp"

#include <cmath>

namespace mvp {

FaceIndex::FaceIndex(const std::vector<WallFace>& faces, double cell_m) : faces_(faces), cell_(cell_m) {
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Eigen::Vector2d lo = faces[i].p0.cwiseMin(faces[i].p1), hi = faces[i].p0.cwiseMax(faces[i].p1);
    for (long x = key(lo.x()); x <= key(hi.x()); ++x) {
      for (long y = key(lo.y()); y <= key(hi.y()); ++y) cells_[pack(x, y)].push_back(i);
    }
  }
}

long FaceIndex::key(double v) const { return static_cast<long>(std::floor(v / cell_)); }

long long FaceIndex::pack(long x, long y) {
  return (static_cast<long long>(x) << 32) ^ static_cast<long long>(static_cast<unsigned long>(y) & 0xffffffffUL);
}

std::optional<std::size_t> FaceIndex::nearest(const Eigen::Vector2d& p, double max_distance_m,
                                              const std::function<bool(const WallFace&)>& accept) const {
  std::optional<std::size_t> best;
  double best_d = max_distance_m;
  const long reach = static_cast<long>(std::ceil(max_distance_m / cell_));
  for (long x = key(p.x()) - reach; x <= key(p.x()) + reach; ++x) {
    for (long y = key(p.y()) - reach; y <= key(p.y()) + reach; ++y) {
      const auto it = cells_.find(pack(x, y));
      if (it == cells_.end()) continue;
      for (std::size_t i : it->second) {
        const double d = faces_[i].distanceToSegment(p);
        if (d <= best_d && (!accept || accept(faces_[i]))) best_d = d, best = i;
      }
    }
  }
  return best;
}

}  // namespace mvp
