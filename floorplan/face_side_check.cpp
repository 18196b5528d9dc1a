#include "floorplan/face_side_check.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {

std::vector<WallFace> keepFreeSidePieces(const std::vector<WallFace>& faces, const FloorPlan& raster, double probe_m) {
  std::vector<WallFace> out;
  for (const auto& face : faces) {
    const double len = face.length();
    const int n = std::max(1, static_cast<int>(std::ceil(len / raster.resolution_m)));
    auto freeAt = [&](int i) {
      const Eigen::Vector2d p = face.p0 + (face.p1 - face.p0) * ((i + 0.5) / n) + probe_m * face.normal;
      const auto px = raster.pixelAt(p);
      return px && raster.walls.at<unsigned char>(*px) == 0;
    };
    int start = -1;
    for (int i = 0; i <= n; ++i) {
      const bool free = i < n && freeAt(i);
      if (free && start < 0) start = i;
      if (!free && start >= 0) {
        WallFace piece = face;
        piece.p0 = face.p0 + (face.p1 - face.p0) * (static_cast<double>(start) / n);
        piece.p1 = face.p0 + (face.p1 - face.p0) * (static_cast<double>(i) / n);
        out.push_back(piece);
        start = -1;
      }
    }
  }
  return out;
}

}  // namespace mvp
