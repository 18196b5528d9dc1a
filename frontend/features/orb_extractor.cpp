#include "frontend/features/orb_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace mvp {
namespace {

constexpr int kPatchRadius = 15;  // ORB's 31x31 patch
constexpr int kFastRing = 3;      // FAST needs 3 pixels around a candidate

// Orientation of the intensity centroid of the circular patch around `pt` (level pixels), degrees.
float intensityCentroidAngle(const cv::Mat& image, const cv::Point2f& pt) {
  const int cx = cvRound(pt.x), cy = cvRound(pt.y);
  double m01 = 0.0, m10 = 0.0;
  for (int dy = -kPatchRadius; dy <= kPatchRadius; ++dy) {
    const int half = static_cast<int>(std::sqrt(kPatchRadius * kPatchRadius - dy * dy));
    const unsigned char* row = image.ptr<unsigned char>(cy + dy);
    for (int dx = -half; dx <= half; ++dx) {
      const double value = row[cx + dx];
      m10 += dx * value;
      m01 += dy * value;
    }
  }
  const double angle = std::atan2(m01, m10) * 180.0 / std::numbers::pi;
  return static_cast<float>(angle < 0 ? angle + 360.0 : angle);
}

// Corners of every cell of `image` (level pixels) whose pixel is valid in `mask`, strongest first.
std::vector<std::vector<cv::KeyPoint>> cellCandidates(const cv::Mat& image, const cv::Mat& mask,
                                                      const OrbExtractorParams& p) {
  const int cell = std::max(8, static_cast<int>(p.cell_px));
  std::vector<std::vector<cv::KeyPoint>> cells;
  for (int y0 = 0; y0 < image.rows; y0 += cell) {
    for (int x0 = 0; x0 < image.cols; x0 += cell) {
      const cv::Rect cell_rect(x0, y0, std::min(cell, image.cols - x0), std::min(cell, image.rows - y0));
      if (cv::countNonZero(mask(cell_rect)) == 0) continue;
      // Grown by FAST's ring so corners on the cell edge are found; clipped to the image.
      const cv::Rect search = cv::Rect(x0 - kFastRing, y0 - kFastRing, cell_rect.width + 2 * kFastRing,
                                       cell_rect.height + 2 * kFastRing) &
                              cv::Rect(0, 0, image.cols, image.rows);
      std::vector<cv::KeyPoint> found;
      for (const int threshold : {p.fast_threshold, p.min_fast_threshold}) {
        std::vector<cv::KeyPoint> raw;
        cv::FAST(image(search), raw, threshold, true);
        for (cv::KeyPoint& kp : raw) {
          kp.pt.x += static_cast<float>(search.x);
          kp.pt.y += static_cast<float>(search.y);
          const cv::Point pixel(cvRound(kp.pt.x), cvRound(kp.pt.y));
          if (cell_rect.contains(pixel) && mask.at<unsigned char>(pixel) != 0) found.push_back(kp);
        }
        if (!found.empty()) break;
      }
      std::sort(found.begin(), found.end(),
                [](const cv::KeyPoint& a, const cv::KeyPoint& b) { return a.response > b.response; });
      cells.push_back(std::move(found));
    }
  }
  return cells;
}

// Round-robin over the cells by rank until `budget` corners are taken.
std::vector<cv::KeyPoint> distribute(const std::vector<std::vector<cv::KeyPoint>>& cells, int budget) {
  std::vector<cv::KeyPoint> chosen;
  for (std::size_t rank = 0; static_cast<int>(chosen.size()) < budget; ++rank) {
    std::vector<cv::KeyPoint> this_rank;
    for (const auto& cell : cells) {
      if (rank < cell.size()) this_rank.push_back(cell[rank]);
    }
    if (this_rank.empty()) break;
    const std::size_t room = static_cast<std::size_t>(budget) - chosen.size();
    if (this_rank.size() > room) {
      // The last rank only partly fits: its strongest corners go first.
      std::nth_element(this_rank.begin(), this_rank.begin() + static_cast<std::ptrdiff_t>(room), this_rank.end(),
                       [](const cv::KeyPoint& a, const cv::KeyPoint& b) { return a.response > b.response; });
      this_rank.resize(room);
    }
    chosen.insert(chosen.end(), this_rank.begin(), this_rank.end());
  }
  return chosen;
}

}  // namespace

OrbExtractorParams OrbExtractorParams::fromConfig(const ConfigNode& node) {
  OrbExtractorParams p;
  p.features_per_camera = node.getInRange<int>("features_per_camera", p.features_per_camera, 10, 100000);
  p.pyramid.scale_factor = node.getInRange<double>("scale_factor", p.pyramid.scale_factor, 1.01, 2.0);
  p.pyramid.levels = node.getInRange<int>("levels", p.pyramid.levels, 1, 16);
  p.fast_threshold = node.getInRange<int>("fast_threshold", p.fast_threshold, 1, 254);
  p.min_fast_threshold = node.getInRange<int>("min_fast_threshold", p.min_fast_threshold, 1, 254);
  p.cell_px = node.getInRange<double>("cell_px", p.cell_px, 8.0, 500.0);
  p.edge_margin_px = node.getInRange<int>("edge_margin_px", p.edge_margin_px, kPatchRadius + 1, 100);
  p.grid_cell_px = node.getInRange<double>("grid_cell_px", p.grid_cell_px, 2.0, 500.0);
  if (p.min_fast_threshold > p.fast_threshold) {
    node.fail("min_fast_threshold", "must not exceed fast_threshold");
  }
  return p;
}

OrbExtractor::OrbExtractor(const OrbExtractorParams& params) : params_(params) {}

std::vector<int> OrbExtractor::levelBudgets() const {
  const int levels = params_.pyramid.levels;
  const double inv = 1.0 / params_.pyramid.scale_factor;
  const double first = params_.features_per_camera * (1.0 - inv) / (1.0 - std::pow(inv, levels));
  std::vector<int> budgets(static_cast<std::size_t>(levels));
  int assigned = 0;
  for (int l = 0; l + 1 < levels; ++l) {
    budgets[static_cast<std::size_t>(l)] = static_cast<int>(std::round(first * std::pow(inv, l)));
    assigned += budgets[static_cast<std::size_t>(l)];
  }
  budgets.back() = std::max(0, params_.features_per_camera - assigned);
  return budgets;
}

// The erosion with the margin's disc costs more than FAST on the whole level, and the mask of a camera
// never changes: each level's mask is made once and kept.
cv::Mat OrbExtractor::levelMask(const cv::Mat& valid_mask, const cv::Size& image_size, int level,
                                const cv::Size& size) const {
  const std::lock_guard lock(mask_cache_mutex_);
  const MaskKey key{valid_mask.data, image_size.width, image_size.height, level};
  if (const auto it = mask_cache_.find(key); it != mask_cache_.end()) return it->second;
  const cv::Mat full_mask = valid_mask.empty() ? cv::Mat(image_size, CV_8UC1, cv::Scalar(255)) : valid_mask;
  cv::Mat level_mask;
  cv::resize(full_mask, level_mask, size, 0, 0, cv::INTER_NEAREST);
  // Eroding with a zero border keeps keypoints away from both the lens edge and the image border.
  const cv::Mat margin_kernel = cv::getStructuringElement(
      cv::MORPH_ELLIPSE, cv::Size(2 * params_.edge_margin_px + 1, 2 * params_.edge_margin_px + 1));
  cv::erode(level_mask, level_mask, margin_kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  // The cache holds the full mask too, so its data pointer (the key) cannot be reused by another mask.
  mask_cache_.emplace(key, level_mask);
  if (!valid_mask.empty()) mask_owners_.push_back(valid_mask);
  return level_mask;
}

CameraFeatures OrbExtractor::extract(const cv::Mat& image, const RigCamera& camera, int camera_index) const {
  const CameraModel& model = *camera.model;
  if (image.type() != CV_8UC1 || image.cols != model.width() || image.rows != model.height()) {
    throw Error(camera.name, "", "feature extraction needs an 8-bit grayscale image of the camera's size " +
                                     std::to_string(model.width()) + "x" + std::to_string(model.height()));
  }

  CameraFeatures features;
  features.camera = camera_index;
  features.pyramid = params_.pyramid;
  std::vector<cv::Mat> descriptor_rows;
  const std::vector<int> budgets = levelBudgets();
  // One level at a time; descriptors from OpenCV's ORB on that level alone (its own pyramid unused).
  const cv::Ptr<cv::ORB> orb = cv::ORB::create(params_.features_per_camera, 1.2f, 1, params_.edge_margin_px, 0, 2,
                                               cv::ORB::HARRIS_SCORE, 2 * kPatchRadius + 1);
  cv::Mat level_image = image;
  for (int level = 0; level < params_.pyramid.levels; ++level) {
    const double scale = params_.pyramid.scale(level);
    const cv::Size size(cvRound(image.cols / scale), cvRound(image.rows / scale));
    if (size.width <= 2 * params_.edge_margin_px || size.height <= 2 * params_.edge_margin_px) break;
    if (level > 0) cv::resize(image, level_image, size, 0, 0, cv::INTER_LINEAR);
    const cv::Mat level_mask = levelMask(camera.valid_mask, image.size(), level, size);

    std::vector<cv::KeyPoint> keypoints =
        distribute(cellCandidates(level_image, level_mask, params_), budgets[static_cast<std::size_t>(level)]);
    for (cv::KeyPoint& kp : keypoints) {
      kp.angle = intensityCentroidAngle(level_image, kp.pt);
      kp.octave = 0;
      kp.size = static_cast<float>(2 * kPatchRadius + 1);
    }
    cv::Mat descriptors;
    orb->compute(level_image, keypoints, descriptors);
    for (std::size_t i = 0; i < keypoints.size(); ++i) {
      cv::KeyPoint kp = keypoints[i];
      kp.pt *= static_cast<float>(scale);
      kp.size *= static_cast<float>(scale);
      kp.octave = level;
      Eigen::Vector3d bearing;
      if (!model.unproject(Eigen::Vector2d(kp.pt.x, kp.pt.y), &bearing)) continue;
      features.keypoints.push_back(kp);
      features.bearings.push_back(bearing);
      descriptor_rows.push_back(descriptors.row(static_cast<int>(i)));
    }
  }
  if (!descriptor_rows.empty()) cv::vconcat(descriptor_rows, features.descriptors);
  features.grid = FeatureGrid(image.cols, image.rows, params_.grid_cell_px, features.keypoints);
  return features;
}

}  // namespace mvp
