#include "floorplan/registration.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace mvp {
namespace {

// A max-pooled copy of the wall raster at `factor` fine pixels per cell, and per cell a soft overlap
// weight: 1 on a wall cell, falling linearly to 0 at `tolerance_cells` from the nearest wall cell.
struct Level {
  double cell_m;
  FloorPlan frame;  // transform of the coarse grid (walls = pooled mask)
  cv::Mat weight;   // CV_32F
};

Level makeLevel(const FloorPlan& raster, int factor, double tolerance_cells) {
  Level level;
  level.cell_m = raster.resolution_m * factor;
  const int cols = (raster.cols() + factor - 1) / factor, rows = (raster.rows() + factor - 1) / factor;
  cv::Mat pooled(rows, cols, CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < raster.rows(); ++r) {
    const unsigned char* line = raster.walls.ptr<unsigned char>(r);
    unsigned char* out = pooled.ptr<unsigned char>(r / factor);
    for (int c = 0; c < raster.cols(); ++c) {
      if (line[c]) out[c / factor] = 255;
    }
  }
  level.frame.walls = pooled;
  level.frame.resolution_m = level.cell_m;
  // The pooled cell (0, rows-1) covers fine pixels whose centres start at the raster's bottom-left
  // pixel; its centre sits (factor-1)/2 fine pixels right of and above that, less the row padding.
  const int pad_rows = rows * factor - raster.rows();
  level.frame.origin_m = raster.origin_m + Eigen::Vector2d(0.5 * (factor - 1), 0.5 * (factor - 1) - pad_rows) * raster.resolution_m;
  cv::Mat distance;
  cv::distanceTransform(pooled == 0, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  level.weight = cv::max(0.0, 1.0 - distance / tolerance_cells);
  return level;
}

struct Pose {
  Eigen::Vector2d offset;
  double yaw;
};

// Integer cell coordinates of the samples under `pose` on `level`'s grid.
std::vector<cv::Point> samplesToCells(const Level& level, const std::vector<Eigen::Vector2d>& samples,
                                      const Eigen::Vector2d& pivot, const Pose& pose) {
  const Eigen::Rotation2Dd rot(pose.yaw);
  std::vector<cv::Point> cells;
  cells.reserve(samples.size());
  for (const auto& s : samples) {
    const Eigen::Vector2d px = level.frame.planToPixel(pivot + rot * (s - pivot) + pose.offset);
    cells.emplace_back(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
  }
  return cells;
}

// Summed weight of the sample cells shifted by (dc, dr) whole cells: translation steps of one cell are
// integer shifts, so the inner loop is a single lookup per sample.
double shiftedScore(const cv::Mat& weight, const std::vector<cv::Point>& cells, int dc, int dr) {
  double score = 0.0;
  for (const auto& c : cells) {
    const int col = c.x + dc, row = c.y + dr;
    if (col >= 0 && row >= 0 && col < weight.cols && row < weight.rows) score += weight.at<float>(row, col);
  }
  return score;
}

// Best pose over yaws x integer shifts (within +-`reach` cells) around `centre`.
Pose searchLevel(const Level& level, const std::vector<Eigen::Vector2d>& samples, const Eigen::Vector2d& pivot,
                 const Pose& centre, const std::vector<double>& yaws, int reach_c, int reach_r) {
  Pose best = centre;
  double best_score = -1.0;
  for (double yaw : yaws) {
    const std::vector<cv::Point> cells = samplesToCells(level, samples, pivot, {centre.offset, yaw});
    for (int dr = -reach_r; dr <= reach_r; ++dr) {
      for (int dc = -reach_c; dc <= reach_c; ++dc) {
        const double s = shiftedScore(level.weight, cells, dc, dr);
        if (s > best_score) {
          best_score = s;
          // +col is +x, +row is -y.
          best = {centre.offset + Eigen::Vector2d(dc, -dr) * level.cell_m, yaw};
        }
      }
    }
  }
  return best;
}

double hardOverlap(const FloorPlan& raster, const std::vector<Eigen::Vector2d>& samples, const Eigen::Vector2d& pivot,
                   const Pose& pose) {
  const Eigen::Rotation2Dd rot(pose.yaw);
  std::size_t hits = 0;
  for (const auto& s : samples) {
    const Eigen::Vector2d p = pivot + rot * (s - pivot) + pose.offset;
    hits += raster.isWall(p.x(), p.y());
  }
  return samples.empty() ? 0.0 : static_cast<double>(hits) / samples.size();
}

// The part of `raster` covering the box [lo, hi] (plan metres), sharing its pixels.
FloorPlan cropPlan(const FloorPlan& raster, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const Eigen::Vector2d a = raster.planToPixel(lo), b = raster.planToPixel(hi);
  const int c0 = std::clamp(static_cast<int>(std::floor(std::min(a.x(), b.x()))), 0, raster.cols() - 1);
  const int c1 = std::clamp(static_cast<int>(std::ceil(std::max(a.x(), b.x()))), 0, raster.cols() - 1);
  const int r0 = std::clamp(static_cast<int>(std::floor(std::min(a.y(), b.y()))), 0, raster.rows() - 1);
  const int r1 = std::clamp(static_cast<int>(std::ceil(std::max(a.y(), b.y()))), 0, raster.rows() - 1);
  FloorPlan crop;
  crop.resolution_m = raster.resolution_m;
  crop.origin_m = raster.pixelToPlan(c0, r1);
  crop.walls = raster.walls(cv::Rect(c0, r0, c1 - c0 + 1, r1 - r0 + 1));
  crop.source = raster.source;
  return crop;
}

std::vector<double> steps(double half_range, double step) {
  std::vector<double> out;
  const int n = step > 0 ? static_cast<int>(std::floor(half_range / step + 1e-9)) : 0;
  for (int i = -n; i <= n; ++i) out.push_back(i * step);
  return out;
}

// Yaws centre + deltas within [-limit, limit], smallest rotation first: on a tie the search keeps the
// first best, so an unconstrained rotation stays at zero.
std::vector<double> around(double centre, const std::vector<double>& deltas, double limit) {
  std::vector<double> out;
  for (double d : deltas) out.push_back(std::clamp(centre + d, -limit, limit));
  std::stable_sort(out.begin(), out.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  return out;
}

}  // namespace

Eigen::Vector2d PlanRegistration::rotate(const Eigen::Vector2d& v) const { return Eigen::Rotation2Dd(yaw_rad) * v; }

Eigen::Vector2d PlanRegistration::apply(const Eigen::Vector2d& p) const {
  return pivot_m + rotate(p - pivot_m) + offset_m;
}

WallFace PlanRegistration::apply(const WallFace& face) const {
  WallFace out = face;
  out.p0 = apply(face.p0);
  out.p1 = apply(face.p1);
  out.normal = rotate(face.normal);
  return out;
}

std::vector<WallFace> PlanRegistration::apply(const std::vector<WallFace>& faces) const {
  std::vector<WallFace> out;
  out.reserve(faces.size());
  for (const auto& f : faces) out.push_back(apply(f));
  return out;
}

PlanRegistration registerToRaster(const std::vector<WallFace>& cad_faces, const FloorPlan& raster,
                                  const RegistrationOptions& options) {
  if (cad_faces.empty()) throw Error(raster.source, "", "registration needs CAD faces");
  if (!raster.hasRaster() || cv::countNonZero(raster.walls) == 0) throw Error(raster.source, "", "registration needs a wall raster");
  // Samples half a raster pixel inside the wall behind each face: on the raster's boundary wall pixels.
  std::vector<Eigen::Vector2d> samples;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  for (const auto& f : cad_faces) {
    const int n = std::max(1, static_cast<int>(f.length() / options.sample_spacing_m));
    for (int i = 0; i < n; ++i) {
      samples.push_back(f.p0 + (f.p1 - f.p0) * ((i + 0.5) / n) - 0.5 * raster.resolution_m * f.normal);
    }
    lo = lo.cwiseMin(f.p0).cwiseMin(f.p1);
    hi = hi.cwiseMax(f.p0).cwiseMax(f.p1);
  }
  const Eigen::Vector2d pivot = 0.5 * (lo + hi);
  std::vector<Eigen::Vector2d> coarse_samples;
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / options.max_coarse_samples);
  for (std::size_t i = 0; i < samples.size(); i += stride) coarse_samples.push_back(samples[i]);

  const double max_yaw = options.max_rotation_deg * M_PI / 180.0;
  // Level 0: every offset that keeps the CAD box overlapping the raster, no rotation (a small rotation
  // moves the samples less than this level's tolerance).
  const Level top = makeLevel(raster, 32, 2.0);
  const Eigen::Vector2d rmin = raster.rasterMin(), rmax = raster.rasterMax();
  const Eigen::Vector2d centre0 = 0.5 * ((rmin - hi) + (rmax - lo));
  const int reach_c = static_cast<int>(std::ceil(0.5 * ((rmax.x() - lo.x()) - (rmin.x() - hi.x())) / top.cell_m));
  const int reach_r = static_cast<int>(std::ceil(0.5 * ((rmax.y() - lo.y()) - (rmin.y() - hi.y())) / top.cell_m));
  Pose best = searchLevel(top, coarse_samples, pivot, {centre0, 0.0}, {0.0}, reach_c, reach_r);
  // Refinement: finer cells in a window of a few coarse cells around the best, with rotations, on the
  // part of the raster the CAD can cover from there.
  const Eigen::Vector2d reach = 0.5 * (hi - lo).norm() * Eigen::Vector2d::Ones() + Eigen::Vector2d::Constant(2.0);
  const FloorPlan near = cropPlan(raster, pivot + best.offset - reach, pivot + best.offset + reach);
  {
    const Level level = makeLevel(near, 8, 1.5);
    best = searchLevel(level, coarse_samples, pivot, best, around(0.0, steps(max_yaw, max_yaw / 8.0), max_yaw), 10, 10);
  }
  {
    const Level level = makeLevel(near, 2, 1.5);
    best = searchLevel(level, samples, pivot, best, around(0.0, steps(max_yaw, max_yaw / 40.0), max_yaw), 10, 10);
  }
  // Final level: single raster pixels, scored by the plain count of samples on wall pixels.
  {
    const Level level = makeLevel(near, 1, 1.0);  // weight 1 on wall pixels only
    best = searchLevel(level, samples, pivot, best, around(best.yaw, steps(max_yaw / 40.0, max_yaw / 200.0), max_yaw), 2, 2);
  }
  const double best_overlap = hardOverlap(raster, samples, pivot, best);
  PlanRegistration out;
  out.offset_m = best.offset;
  out.yaw_rad = best.yaw;
  out.pivot_m = pivot;
  out.overlap = best_overlap;
  return out;
}

}  // namespace mvp
