#include "semantics/vertical_wall_fitter.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "core/median.hpp"

namespace mvp {
namespace {

struct Line2 {
  Eigen::Vector2d normal;  // unit
  double distance;         // normal . p = distance
  double residual(const Eigen::Vector3d& p) const { return normal.dot(p.head<2>()) - distance; }
};

// Total least squares in the horizontal plane: the line through the centroid along the main axis.
Line2 fitLine(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (std::size_t i : indices) centroid += points[i].head<2>();
  centroid /= static_cast<double>(indices.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t i : indices) {
    const Eigen::Vector2d d = points[i].head<2>() - centroid;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  const Eigen::Vector2d normal = eigen.eigenvectors().col(0);  // smallest spread
  return {normal, normal.dot(centroid)};
}

std::vector<std::size_t> inliersOf(const Line2& line, const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<std::size_t>& candidates, double threshold) {
  std::vector<std::size_t> out;
  for (std::size_t i : candidates) {
    if (std::abs(line.residual(points[i])) < threshold) out.push_back(i);
  }
  return out;
}

VerticalPlane planeOf(const Line2& line) {
  return VerticalPlane{std::atan2(line.normal.y(), line.normal.x()), line.distance};
}

// The largest run of inliers along the line without a gap that splits it: one above `max_gap`, unless
// it is at most `max_closed_gap` and `gap_is_open` says it is closed. At either end, the points past a
// bridged gap are dropped while there are fewer than `min_past_closed` of them.
std::vector<std::size_t> largestContiguousRun(const Line2& line, const std::vector<Eigen::Vector3d>& points,
                                              std::vector<std::size_t> inliers, double max_gap, double max_closed_gap,
                                              int min_past_closed, const GapIsOpen& gap_is_open) {
  const Eigen::Vector2d along(-line.normal.y(), line.normal.x());
  std::sort(inliers.begin(), inliers.end(), [&](std::size_t a, std::size_t b) {
    return along.dot(points[a].head<2>()) < along.dot(points[b].head<2>());
  });
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (std::size_t i : inliers) z_min = std::min(z_min, points[i].z()), z_max = std::max(z_max, points[i].z());
  const auto gapBefore = [&](std::size_t k) {
    return along.dot(points[inliers[k]].head<2>() - points[inliers[k - 1]].head<2>());
  };
  const auto splits = [&](std::size_t k) {
    const double gap = gapBefore(k);
    if (gap <= max_gap) return false;
    if (gap > max_closed_gap || !gap_is_open) return true;
    const Eigen::Vector2d a = points[inliers[k - 1]].head<2>(), b = points[inliers[k]].head<2>();
    const Eigen::Vector2d foot = line.distance * line.normal;
    return gap_is_open(planeOf(line), foot + along.dot(a) * along, foot + along.dot(b) * along, z_min, z_max);
  };
  std::size_t best_begin = 0, best_end = 0, begin = 0;
  for (std::size_t k = 1; k <= inliers.size(); ++k) {
    if (k < inliers.size() && !splits(k)) continue;
    if (k - begin > best_end - best_begin) best_begin = begin, best_end = k;
    begin = k;
  }
  // Every gap above max_gap inside the run was judged closed and bridged. A bridge needs min_past_closed
  // points beyond it: the thinner ends past one are cut, then the next bridge in is asked the same.
  const auto past = static_cast<std::size_t>(std::max(min_past_closed, 1));
  for (bool trimmed = true; trimmed && best_end > best_begin;) {
    trimmed = false;
    for (std::size_t k = best_begin; k + 1 < best_end && k + 1 < best_begin + past; ++k) {
      if (gapBefore(k + 1) <= max_gap) continue;
      best_begin = k + 1, trimmed = true;
      break;
    }
    for (std::size_t k = best_end - 1; k > best_begin && k + past > best_end; --k) {
      if (gapBefore(k) <= max_gap) continue;
      best_end = k, trimmed = true;
      break;
    }
  }
  return {inliers.begin() + static_cast<long>(best_begin), inliers.begin() + static_cast<long>(best_end)};
}

// Angle between a horizontal direction (any length) and the line's normal, either side, in [0, 90] deg.
double angleToNormalDeg(const Line2& line, const Eigen::Vector2d& direction) {
  return std::acos(std::min(1.0, std::abs(line.normal.dot(direction.normalized())))) * 180.0 / M_PI;
}

// Median angle between the run's viewing directions, made horizontal, and the line's normal;
// points without a direction (zero) are left out, and with none the test passes (0).
double medianViewAngleDeg(const Line2& line, const std::vector<Eigen::Vector3d>& directions,
                          const std::vector<std::size_t>& run) {
  std::vector<double> angles;
  angles.reserve(run.size());
  for (std::size_t i : run) {
    const Eigen::Vector2d d = directions[i].head<2>();
    if (d.norm() < 1e-9) continue;
    angles.push_back(angleToNormalDeg(line, d));
  }
  if (angles.empty()) return 0.0;
  return upperMedian(std::move(angles));
}

// +1 when most of the run's points were seen from the side `line.normal` points to, -1 when most were
// seen from the other side, 0 without viewing directions (or a tie). A direction runs from the cameras
// to the point, so a point seen from the normal's side has one against the normal.
int seenFromSide(const Line2& line, const std::vector<Eigen::Vector3d>& directions,
                 const std::vector<std::size_t>& run) {
  if (directions.empty()) return 0;
  int votes = 0;
  for (std::size_t i : run) {
    const double along_normal = line.normal.dot(directions[i].head<2>());
    if (along_normal != 0.0) votes += along_normal < 0.0 ? 1 : -1;
  }
  return (votes > 0) - (votes < 0);
}

FittedWall describe(const Line2& fitted, const std::vector<Eigen::Vector3d>& points, std::vector<std::size_t> run,
                    const Eigen::Vector3d& viewpoint, const std::vector<Eigen::Vector3d>& viewing_directions) {
  Line2 line = fitted;
  // The normal points to the free side: the side the points were seen from, else the viewpoint's.
  const int seen_side = seenFromSide(line, viewing_directions, run);
  if (seen_side < 0 || (seen_side == 0 && line.residual(viewpoint) < 0)) line = {-line.normal, -line.distance};
  const Eigen::Vector2d along(-line.normal.y(), line.normal.x());
  double s_min = std::numeric_limits<double>::infinity(), s_max = -s_min, squares = 0.0;
  FittedWall wall;
  wall.z_min = std::numeric_limits<double>::infinity();
  wall.z_max = -wall.z_min;
  for (std::size_t i : run) {
    const double s = along.dot(points[i].head<2>());
    s_min = std::min(s_min, s), s_max = std::max(s_max, s);
    wall.z_min = std::min(wall.z_min, points[i].z()), wall.z_max = std::max(wall.z_max, points[i].z());
    squares += line.residual(points[i]) * line.residual(points[i]);
  }
  const Eigen::Vector2d foot = line.distance * line.normal;
  wall.plane = planeOf(line);
  wall.p0 = foot + s_min * along;
  wall.p1 = foot + s_max * along;
  wall.rms_m = std::sqrt(squares / static_cast<double>(run.size()));
  wall.incidence_deg = angleToNormalDeg(line, 0.5 * (wall.p0 + wall.p1) - viewpoint.head<2>());
  if (!viewing_directions.empty()) wall.view_angle_deg = medianViewAngleDeg(line, viewing_directions, run);
  wall.inliers = std::move(run);
  return wall;
}

}  // namespace

WallFitParams WallFitParams::fromConfig(const ConfigNode& node) {
  WallFitParams p;
  p.inlier_threshold_m = node.getInRange<double>("inlier_threshold_m", p.inlier_threshold_m, 1e-4, 10.0);
  p.iterations = node.getInRange<int>("iterations", p.iterations, 1, 100000);
  p.min_inliers = node.getInRange<int>("min_inliers", p.min_inliers, 2, 1000000);
  p.min_length_m = node.getInRange<double>("min_length_m", p.min_length_m, 0.0, 1000.0);
  p.max_incidence_deg = node.getInRange<double>("max_incidence_deg", p.max_incidence_deg, 0.0, 90.0);
  p.max_view_angle_deg = node.getInRange<double>("max_view_angle_deg", p.max_view_angle_deg, 0.0, 90.0);
  p.max_gap_m = node.getInRange<double>("max_gap_m", p.max_gap_m, 0.0, 1000.0);
  p.max_closed_gap_m = node.getInRange<double>("max_closed_gap_m", p.max_closed_gap_m, 0.0, 1000.0);
  p.min_points_past_closed_gap =
      node.getInRange<int>("min_points_past_closed_gap", p.min_points_past_closed_gap, 1, 1000000);
  p.contiguity_check = node.get<bool>("contiguity_check", p.contiguity_check);
  p.min_sample_separation_m = node.getInRange<double>("min_sample_separation_m", p.min_sample_separation_m, 0.0, 100.0);
  p.max_walls = node.getInRange<int>("max_walls", p.max_walls, 0, 10000);
  p.max_rejections = node.getInRange<int>("max_rejections", p.max_rejections, 0, 10000);
  p.seed = node.get<std::uint64_t>("seed", p.seed);
  return p;
}

std::vector<FittedWall> fitVerticalWalls(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint,
                                         const WallFitParams& params,
                                         const std::vector<Eigen::Vector3d>& viewing_directions,
                                         const GapIsOpen& gap_is_open) {
  if (!viewing_directions.empty() && viewing_directions.size() != points.size()) {
    throw std::invalid_argument("fitVerticalWalls: one viewing direction per point");
  }
  std::vector<std::size_t> remaining(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) remaining[i] = i;
  std::mt19937_64 rng(params.seed);
  const double t2 = params.inlier_threshold_m * params.inlier_threshold_m;
  std::vector<FittedWall> walls;
  const auto setAside = [&](const std::vector<std::size_t>& indices) {
    std::vector<char> used(points.size(), 0);
    for (std::size_t i : indices) used[i] = 1;
    remaining.erase(std::remove_if(remaining.begin(), remaining.end(), [&](std::size_t i) { return used[i]; }),
                    remaining.end());
  };
  int rejections = 0;
  while (static_cast<int>(walls.size()) < params.max_walls && rejections <= params.max_rejections &&
         remaining.size() >= static_cast<std::size_t>(std::max(params.min_inliers, 2))) {
    std::uniform_int_distribution<std::size_t> pick(0, remaining.size() - 1);
    double best_cost = std::numeric_limits<double>::infinity();
    Line2 best{};
    for (int it = 0; it < params.iterations; ++it) {
      const Eigen::Vector2d a = points[remaining[pick(rng)]].head<2>();
      const Eigen::Vector2d b = points[remaining[pick(rng)]].head<2>();
      const Eigen::Vector2d d = b - a;
      if (d.norm() < params.min_sample_separation_m) continue;
      const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized();
      const Line2 line{n, n.dot(a)};
      double cost = 0.0;
      for (std::size_t i : remaining) cost += std::min(line.residual(points[i]) * line.residual(points[i]), t2);
      if (cost < best_cost) best_cost = cost, best = line;
    }
    if (!std::isfinite(best_cost)) break;
    // Refit on the inliers, then take the contiguous segment and refit on it alone.
    std::vector<std::size_t> inliers = inliersOf(best, points, remaining, params.inlier_threshold_m);
    if (inliers.size() < 2) break;
    const Line2 refined = fitLine(points, inliers);
    inliers = inliersOf(refined, points, remaining, params.inlier_threshold_m);
    std::vector<std::size_t> run =
        params.contiguity_check
            ? largestContiguousRun(refined, points, inliers, params.max_gap_m, params.max_closed_gap_m,
                                   params.min_points_past_closed_gap, gap_is_open)
            : inliers;
    if (run.size() < 2) {
      setAside(inliers);
      ++rejections;
      continue;
    }
    FittedWall wall = describe(fitLine(points, run), points, run, viewpoint, viewing_directions);
    setAside(wall.inliers);
    const bool faces_away = wall.plane.signedDistance(viewpoint) < 0.0;
    if (run.size() < static_cast<std::size_t>(params.min_inliers) || (wall.p1 - wall.p0).norm() < params.min_length_m ||
        wall.view_angle_deg > params.max_view_angle_deg || wall.incidence_deg > params.max_incidence_deg ||
        faces_away) {
      ++rejections;
      continue;
    }
    walls.push_back(std::move(wall));
  }
  return walls;
}

}  // namespace mvp
