#pragma once
// Buckets keypoint indices by pixel cell so that a radius search around a predicted pixel visits only
// the few cells it overlaps (the search of matching by projection).
#include <Eigen/Core>
#include <opencv2/core/types.hpp>
#include <vector>

namespace mvp {

class FeatureGrid {
 public:
  FeatureGrid() = default;
  FeatureGrid(int width, int height, double cell_px, const std::vector<cv::KeyPoint>& keypoints);

  // Indices of keypoints within `radius` pixels of `uv` whose level is in [min_level, max_level].
  std::vector<int> query(const Eigen::Vector2d& uv, double radius, int min_level, int max_level) const;

 private:
  int cols_ = 0;
  int rows_ = 0;
  double cell_px_ = 1.0;
  struct Entry {
    int index;
    float x, y;
    int level;
  };
  // Positions are copied in, so the grid stays valid when its owner is copied or moved.
  std::vector<std::vector<Entry>> cells_;
};

}  // namespace mvp
