#include "frontend/matching/two_view_matcher.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "frontend/features/descriptor_distance.hpp"

namespace mvp {
namespace {

constexpr int kNone = std::numeric_limits<int>::max();

// Best and second-best Hamming distance of one query over a candidate set.
struct Competition {
  int best = kNone;
  int second = kNone;
  int best_index = -1;

  void offer(int index, int distance) {
    if (distance < best) {
      second = best;
      best = distance;
      best_index = index;
    } else if (distance < second) {
      second = distance;
    }
  }
  bool accepted(int max_distance, double ratio) const {
    return best_index >= 0 && best <= max_distance && (second == kNone || best <= ratio * second);
  }
};

// Keeps, for every keypoint of b, only its closest claim.
std::vector<BearingMatch> uniqueInB(const std::vector<BearingMatch>& claims, std::size_t b_size) {
  std::vector<int> owner(b_size, -1);
  for (std::size_t i = 0; i < claims.size(); ++i) {
    int& o = owner[static_cast<std::size_t>(claims[i].b)];
    if (o < 0 || claims[i].distance < claims[static_cast<std::size_t>(o)].distance) o = static_cast<int>(i);
  }
  std::vector<BearingMatch> matches;
  for (std::size_t i = 0; i < claims.size(); ++i) {
    if (owner[static_cast<std::size_t>(claims[i].b)] == static_cast<int>(i)) matches.push_back(claims[i]);
  }
  return matches;
}

}  // namespace

WindowMatcherParams WindowMatcherParams::fromConfig(const ConfigNode& node) {
  WindowMatcherParams p;
  p.window_px = node.getInRange<double>("window_px", p.window_px, 1.0, 2000.0);
  p.max_distance = node.getInRange<int>("max_distance", p.max_distance, 1, 256);
  p.ratio = node.getInRange<double>("ratio", p.ratio, 0.1, 1.0);
  return p;
}

EpipolarMatcherParams EpipolarMatcherParams::fromConfig(const ConfigNode& node) {
  EpipolarMatcherParams p;
  p.max_angle_deg = node.getInRange<double>("max_angle_deg", p.max_angle_deg, 0.01, 10.0);
  p.max_distance = node.getInRange<int>("max_distance", p.max_distance, 1, 256);
  p.ratio = node.getInRange<double>("ratio", p.ratio, 0.1, 1.0);
  p.level_window = node.getInRange<int>("level_window", p.level_window, 0, 16);
  return p;
}

std::vector<BearingMatch> matchInWindow(const CameraFeatures& a, const CameraFeatures& b, const CameraModel& camera_b,
                                        const Eigen::Matrix3d& R_b_a, const WindowMatcherParams& params) {
  std::vector<BearingMatch> claims;
  for (std::size_t i = 0; i < a.size(); ++i) {
    Eigen::Vector2d uv;
    if (!camera_b.project(R_b_a * a.bearings[i], &uv)) continue;
    const int level = a.keypoints[i].octave;
    Competition competition;
    for (const int k : b.grid.query(uv, params.window_px, level, level)) {
      competition.offer(k, descriptorDistance(a.descriptor(i), b.descriptor(static_cast<std::size_t>(k))));
    }
    if (competition.accepted(params.max_distance, params.ratio)) {
      claims.push_back({static_cast<int>(i), competition.best_index, competition.best});
    }
  }
  return uniqueInB(claims, b.size());
}

double epipolarAngle(const Eigen::Vector3d& f_a, const Eigen::Vector3d& f_b, const SE3& T_b_a) {
  const Eigen::Vector3d normal = T_b_a.translation().cross(T_b_a.rotation() * f_a);
  const double n = normal.norm();
  if (n < 1e-12) return 0.0;  // the ray passes through the other centre: every bearing is on its plane
  return std::asin(std::min(1.0, std::abs(normal.dot(f_b)) / (n * f_b.norm())));
}

std::vector<BearingMatch> matchAlongEpipolar(const CameraFeatures& a, const CameraFeatures& b, const SE3& T_b_a,
                                             const EpipolarMatcherParams& params, const std::vector<bool>* skip_a,
                                             const std::vector<bool>* skip_b) {
  // epipolarAngle(f_a, f_b) <= max_angle, without its asin: |n . f_b| <= sin(max_angle) |f_b| with the
  // plane's unit normal n computed once per keypoint of a (the all-pairs loop is local mapping's hot spot).
  const double max_sin = std::sin(std::min(params.max_angle_deg, 90.0) * std::numbers::pi / 180.0);
  std::vector<double> limit_b(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) limit_b[k] = max_sin * b.bearings[k].norm();
  std::vector<BearingMatch> claims;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (skip_a && (*skip_a)[i]) continue;
    Eigen::Vector3d normal = T_b_a.translation().cross(T_b_a.rotation() * a.bearings[i]);
    const double n = normal.norm();
    // A ray through the other centre has every bearing on its plane.
    normal = n < 1e-12 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(normal / n);
    Competition competition;
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (skip_b && (*skip_b)[k]) continue;
      if (std::abs(a.keypoints[i].octave - b.keypoints[k].octave) > params.level_window) continue;
      if (std::abs(normal.dot(b.bearings[k])) > limit_b[k]) continue;
      competition.offer(static_cast<int>(k), descriptorDistance(a.descriptor(i), b.descriptor(k)));
    }
    if (competition.accepted(params.max_distance, params.ratio)) {
      claims.push_back({static_cast<int>(i), competition.best_index, competition.best});
    }
  }
  return uniqueInB(claims, b.size());
}

}  // namespace mvp
