#include "floorplan/wall_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace mvp {

WallClassifier::WallClassifier(const FloorPlan& plan, const WallClassOptions& options)
    : plan_(plan), options_(options) {
  factor_ = std::max(1.0, options.footprint_resolution_m / plan.resolution_m);
  const int cols = std::max(1, static_cast<int>(std::ceil(plan.cols() / factor_)));
  const int rows = std::max(1, static_cast<int>(std::ceil(plan.rows() / factor_)));
  // Max-pooling keeps thin walls: a coarse cell is wall when any fine pixel in it is.
  cv::Mat coarse(rows, cols, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < plan.rows(); ++r) {
    const unsigned char* line = plan.walls.ptr<unsigned char>(r);
    unsigned char* out = coarse.ptr<unsigned char>(static_cast<int>(r / factor_));
    for (int c = 0; c < plan.cols(); ++c) {
      if (line[c]) out[static_cast<int>(c / factor_)] = 255;
    }
  }
  // Footprint: close door-sized gaps, then everything free reachable from the border is outside.
  const int k = std::max(3, static_cast<int>(std::lround(options.closing_m / (factor_ * plan.resolution_m))) | 1);
  // Padded by the kernel so the closing does not erode walls near the image border.
  cv::Mat padded;
  cv::copyMakeBorder(coarse, padded, k, k, k, k, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::morphologyEx(padded, padded, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128));
  outside_ = (padded(cv::Rect(k, k, cols, rows)) == 128);

  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(coarse, labels, stats, centroids, 8, CV_32S);
  const double max_cells = options.column_max_size_m / (factor_ * plan.resolution_m);
  std::vector<unsigned char> is_column(count, 0);
  for (int i = 1; i < count; ++i) {
    is_column[i] = stats.at<int>(i, cv::CC_STAT_WIDTH) <= max_cells && stats.at<int>(i, cv::CC_STAT_HEIGHT) <= max_cells;
  }
  column_ = cv::Mat(rows, cols, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (is_column[labels.at<int>(r, c)]) column_.at<unsigned char>(r, c) = 255;
    }
  }
}

std::optional<cv::Point> WallClassifier::coarseCell(const Eigen::Vector2d& p) const {
  const auto fine = plan_.pixelAt(p);
  if (!fine) return std::nullopt;
  return cv::Point(static_cast<int>(fine->x / factor_), static_cast<int>(fine->y / factor_));
}

bool WallClassifier::isOutside(const Eigen::Vector2d& p) const {
  const auto cell = coarseCell(p);
  return !cell || outside_.at<unsigned char>(*cell) != 0;  // beyond the raster is outside too
}

bool WallClassifier::isColumnAt(const Eigen::Vector2d& p) const {
  const auto cell = coarseCell(p);
  return cell && column_.at<unsigned char>(*cell) != 0;
}

WallClass WallClassifier::classify(const WallFace& face) const {
  int exterior_votes = 0, column_votes = 0;
  const double step = plan_.resolution_m;
  constexpr int kSamples = 3;
  for (int s = 1; s <= kSamples; ++s) {
    const Eigen::Vector2d p = face.p0 + (face.p1 - face.p0) * (static_cast<double>(s) / (kSamples + 1));
    column_votes += isColumnAt(p - 2.0 * step * face.normal);
    if (isOutside(p + 0.25 * face.normal)) {
      ++exterior_votes;
      continue;
    }
    // Walk through the wall behind the face (and any slot inside it, e.g. a window recess) up to a wall
    // thickness, looking for the outside on its other side.
    for (double depth = 2.0 * step; depth <= options_.max_wall_thickness_m + 0.2; depth += step) {
      const Eigen::Vector2d q = p - depth * face.normal;
      if (!plan_.isWall(q.x(), q.y()) && isOutside(q)) {
        ++exterior_votes;
        break;
      }
    }
  }
  if (column_votes * 2 > kSamples) return WallClass::Column;
  return exterior_votes * 2 > kSamples ? WallClass::Exterior : WallClass::Interior;
}

void classifyFaces(FloorPlan& plan, const WallClassOptions& options) {
  const WallClassifier classifier(plan, options);
  for (auto& face : plan.faces) face.wall_class = classifier.classify(face);
}

}  // namespace mvp
