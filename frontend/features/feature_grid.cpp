#include "frontend/features/feature_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace mvp {

FeatureGrid::FeatureGrid(int width, int height, double cell_px, const std::vector<cv::KeyPoint>& keypoints)
    : cell_px_(cell_px) {
  if (!(cell_px > 0) || width <= 0 || height <= 0) throw Error("feature grid", "", "cell and image sizes must be positive");
  cols_ = static_cast<int>(std::ceil(width / cell_px));
  rows_ = static_cast<int>(std::ceil(height / cell_px));
  cells_.resize(static_cast<std::size_t>(cols_ * rows_));
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    const int cx = std::clamp(static_cast<int>(keypoints[i].pt.x / cell_px_), 0, cols_ - 1);
    const int cy = std::clamp(static_cast<int>(keypoints[i].pt.y / cell_px_), 0, rows_ - 1);
    cells_[static_cast<std::size_t>(cy * cols_ + cx)].push_back(
        {static_cast<int>(i), keypoints[i].pt.x, keypoints[i].pt.y, keypoints[i].octave});
  }
}

std::vector<int> FeatureGrid::query(const Eigen::Vector2d& uv, double radius, int min_level, int max_level) const {
  std::vector<int> found;
  if (cells_.empty()) return found;
  const int x0 = std::max(0, static_cast<int>(std::floor((uv.x() - radius) / cell_px_)));
  const int x1 = std::min(cols_ - 1, static_cast<int>(std::floor((uv.x() + radius) / cell_px_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((uv.y() - radius) / cell_px_)));
  const int y1 = std::min(rows_ - 1, static_cast<int>(std::floor((uv.y() + radius) / cell_px_)));
  const double r2 = radius * radius;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      for (const Entry& e : cells_[static_cast<std::size_t>(cy * cols_ + cx)]) {
        if (e.level < min_level || e.level > max_level) continue;
        const double dx = e.x - uv.x(), dy = e.y - uv.y();
        if (dx * dx + dy * dy <= r2) found.push_back(e.index);
      }
    }
  }
  return found;
}

}  // namespace mvp
