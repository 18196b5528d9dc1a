#pragma once
// ORB features on one fisheye image, restricted to the camera's validity mask and spread evenly.
//
// Per pyramid level the image is cut into cells; FAST runs in every cell that holds valid pixels, first
// with `fast_threshold` and, where that finds nothing, with `min_fast_threshold`, so low-texture concrete
// still yields corners. The level's share of the budget is then taken round-robin over the cells
// (every cell's strongest corner, then every cell's second, ...), so strong texture in one place cannot
// take the budget of the rest of the image. Orientation is the intensity centroid; descriptors are
// OpenCV's ORB on the level image. Keypoints stay `edge_margin_px` away from the mask border, so no
// descriptor patch reaches into the black ring outside the lens.
#include <map>
#include <mutex>
#include <opencv2/core.hpp>
#include <tuple>
#include <vector>

#include "core/config/config.hpp"
#include "core/rig.hpp"
#include "frontend/features/camera_features.hpp"

namespace mvp {

struct OrbExtractorParams {
  int features_per_camera = 1000;  // ORB-SLAM3 default for monocular
  ScalePyramid pyramid;            // scale_factor 1.2, levels 8 (ORB-SLAM3)
  int fast_threshold = 20;         // ORB-SLAM3 iniThFAST
  int min_fast_threshold = 7;      // ORB-SLAM3 minThFAST
  double cell_px = 35.0;           // detection cell at every level, pixels of that level
  int edge_margin_px = 19;         // ORB-SLAM3 EDGE_THRESHOLD: patch radius 15 plus FAST's ring
  double grid_cell_px = 20.0;      // cell of the search grid (level-0 pixels)

  // Keys: features_per_camera, scale_factor, levels, fast_threshold, min_fast_threshold, cell_px,
  // edge_margin_px, grid_cell_px; all optional with the defaults above.
  static OrbExtractorParams fromConfig(const ConfigNode& node);
};

class OrbExtractor {
 public:
  explicit OrbExtractor(const OrbExtractorParams& params = {});

  // `image` is 8-bit grayscale of the camera's size; `camera_index` is recorded in the result.
  CameraFeatures extract(const cv::Mat& image, const RigCamera& camera, int camera_index) const;

  const OrbExtractorParams& params() const { return params_; }

 private:
  // The level's budget under a geometric share (levels shrink by scale^2 in area, by scale in budget).
  std::vector<int> levelBudgets() const;
  // The camera's validity mask (empty = all valid) at `level`, eroded by the edge margin; cached per
  // mask and level.
  cv::Mat levelMask(const cv::Mat& valid_mask, const cv::Size& image_size, int level, const cv::Size& size) const;

  OrbExtractorParams params_;
  using MaskKey = std::tuple<const unsigned char*, int, int, int>;
  mutable std::mutex mask_cache_mutex_;
  mutable std::map<MaskKey, cv::Mat> mask_cache_;
  mutable std::vector<cv::Mat> mask_owners_;
};

}  // namespace mvp
