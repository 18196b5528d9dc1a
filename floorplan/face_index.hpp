#pragma once
// Faces bucketed on a square grid, so point queries (nearest face, any face within a distance) look
// only at faces near the point instead of the whole plan.
#include <functional>
#include <optional>
#include <unordered_map>
#include <vector>

#include "floorplan/wall_face.hpp"

namespace mvp {

class FaceIndex {
 public:
  // `faces` must outlive the index. `cell_m` should be at least the largest query distance.
  FaceIndex(const std::vector<WallFace>& faces, double cell_m = 1.0);

  // Index of the nearest face within `max_distance_m` that passes `accept` (all faces when empty).
  std::optional<std::size_t> nearest(const Eigen::Vector2d& p, double max_distance_m,
                                     const std::function<bool(const WallFace&)>& accept = {}) const;

 private:
  long key(double v) const;
  static long long pack(long x, long y);

  const std::vector<WallFace>& faces_;
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace mvp
