#include "floorplan/raster_face_extraction.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace mvp {
namespace {

using Contour = std::vector<cv::Point>;

double distanceToChord(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  if (len < 1e-9) return std::hypot(p.x - a.x, p.y - a.y);
  return std::abs(d.x * (p.y - a.y) - d.y * (p.x - a.x)) / len;
}

// Breakpoints (indices into the closed contour, 0 and size() included) of a Douglas-Peucker
// simplification with tolerance `eps` pixels. Iterative so long contours cannot exhaust the stack.
std::vector<int> simplifyClosed(const Contour& contour, double eps) {
  const int n = static_cast<int>(contour.size());
  auto at = [&](int i) { return cv::Point2d(contour[i % n]); };
  int far = 0;
  double far_d = -1.0;
  for (int i = 0; i < n; ++i) {
    const double d = std::hypot(contour[i].x - contour[0].x, contour[i].y - contour[0].y);
    if (d > far_d) far_d = d, far = i;
  }
  std::vector<int> breaks{0, n};
  if (far > 0) breaks.push_back(far);
  std::vector<std::pair<int, int>> todo{{0, far > 0 ? far : n}};
  if (far > 0) todo.emplace_back(far, n);
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    int split = -1;
    double worst = eps;
    for (int k = i + 1; k < j; ++k) {
      const double d = distanceToChord(at(k), at(i), at(j));
      if (d > worst) worst = d, split = k;
    }
    if (split < 0) continue;
    breaks.push_back(split);
    todo.emplace_back(i, split);
    todo.emplace_back(split, j);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  return breaks;
}

bool isFreePixel(const cv::Mat& walls, const cv::Point2d& p) {
  const int col = static_cast<int>(std::lround(p.x));
  const int row = static_cast<int>(std::lround(p.y));
  // Outside the raster counts as not free: no face is made along the image border.
  if (col < 0 || row < 0 || col >= walls.cols || row >= walls.rows) return false;
  return walls.at<unsigned char>(row, col) == 0;
}

struct PixelFace {
  cv::Point2d a, b, normal;  // pixel coordinates (x = col, y = row down)
};

// Least-squares line through the run's points (corners trimmed), its ends projected onto it, and the
// free side found by sampling both sides. Empty when the run has no clear free side.
std::optional<PixelFace> fitRun(const Contour& contour, int i, int j, const cv::Mat& walls, double eps) {
  const int n = static_cast<int>(contour.size());
  const int count = j - i + 1;
  const int trim = std::min(3, count / 4);  // corner pixels bend towards the next run
  std::vector<cv::Point2f> points;
  points.reserve(count);
  for (int k = i + trim; k <= j - trim; ++k) points.emplace_back(contour[k % n]);
  if (points.size() < 2) return std::nullopt;
  cv::Vec4f line;
  cv::fitLine(points, line, cv::DIST_L2, 0, 0.01, 0.01);
  const cv::Point2d dir(line[0], line[1]);
  const cv::Point2d base(line[2], line[3]);
  for (const auto& p : points) {
    if (std::abs(dir.x * (p.y - base.y) - dir.y * (p.x - base.x)) > 2.0 * eps) return std::nullopt;
  }
  auto project = [&](const cv::Point2d& p) { return base + dir * ((p - base).dot(dir)); };
  PixelFace face{project(cv::Point2d(contour[i % n])), project(cv::Point2d(contour[j % n])), {-dir.y, dir.x}};
  int free_plus = 0, free_minus = 0;
  constexpr int kSamples = 9;
  for (int s = 1; s <= kSamples; ++s) {
    const cv::Point2d p = face.a + (face.b - face.a) * (static_cast<double>(s) / (kSamples + 1));
    free_plus += isFreePixel(walls, p + 2.0 * face.normal);
    free_minus += isFreePixel(walls, p - 2.0 * face.normal);
  }
  if (free_plus == free_minus || std::max(free_plus, free_minus) < kSamples / 2) return std::nullopt;
  if (free_minus > free_plus) face.normal = -face.normal;
  // Contour points are wall-pixel centres; the wall surface is the pixel edge half a pixel further out.
  face.a += 0.5 * face.normal;
  face.b += 0.5 * face.normal;
  return face;
}

}  // namespace

std::vector<WallFace> extractRasterFaces(const FloorPlan& plan, const RasterFaceOptions& options) {
  std::vector<Contour> contours;
  cv::findContours(plan.walls.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  const double eps = std::max(1.0, options.line_tolerance_m / plan.resolution_m);
  const double min_len = options.min_face_length_m / plan.resolution_m;
  std::vector<WallFace> faces;
  for (const Contour& contour : contours) {
    if (contour.size() < 4) continue;
    const std::vector<int> breaks = simplifyClosed(contour, eps);
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
      const int i = breaks[k], j = breaks[k + 1];
      const cv::Point2d chord = cv::Point2d(contour[j % contour.size()]) - cv::Point2d(contour[i]);
      if (std::hypot(chord.x, chord.y) < min_len) continue;
      const auto fitted = fitRun(contour, i, j, plan.walls, eps);
      if (!fitted) continue;
      WallFace face;
      face.p0 = plan.pixelToPlan(fitted->a.x, fitted->a.y);
      face.p1 = plan.pixelToPlan(fitted->b.x, fitted->b.y);
      face.normal = Eigen::Vector2d(fitted->normal.x, -fitted->normal.y).normalized();  // rows point down
      faces.push_back(face);
    }
  }
  return faces;
}

}  // namespace mvp
