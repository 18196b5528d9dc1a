#include "eval/wall_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "eval/wall_geometry.hpp"

namespace mvp::eval {
namespace {

Segment2 segmentOf(const WallFace& face) { return {face.p0, face.p1}; }

bool isSupported(const WallFace& wall, const std::vector<Eigen::Vector3d>& points, const WallRules& rules) {
  const Segment2 segment = segmentOf(wall);
  std::size_t supporting = 0;
  for (const Eigen::Vector3d& p : points) {
    if (distanceToSegment(p.head<2>(), segment) <= rules.support_distance_m && ++supporting >= rules.min_support_points) {
      return true;
    }
  }
  return false;
}

double safeRatio(std::size_t numerator, std::size_t denominator) {
  return denominator == 0 ? 0.0 : static_cast<double>(numerator) / static_cast<double>(denominator);
}

// The ground-truth wall among `candidates` that `detection` lies on with the smallest mean distance.
std::optional<std::size_t> bestWall(const WallFace& detection, const std::vector<Wall>& ground_truth,
                                    const std::vector<std::size_t>& candidates, const WallRules& rules,
                                    double* distance) {
  std::optional<std::size_t> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t g : candidates) {
    if (!liesOn(detection, ground_truth[g].face, rules)) continue;
    const double d = meanDistanceToLine(segmentOf(detection), segmentOf(ground_truth[g].face));
    if (d < best_distance) {
      best_distance = d;
      best = g;
    }
  }
  if (distance) *distance = best_distance;
  return best;
}

MatchStatus judgeMatch(const Wall& detection, const std::optional<WallFace>& correct_face, const WallRules& rules) {
  if (!detection.plan_face) return correct_face ? MatchStatus::kMissed : MatchStatus::kRightlyUnmatched;
  if (correct_face && facesCoincide(*detection.plan_face, *correct_face, rules)) return MatchStatus::kCorrect;
  return MatchStatus::kWrong;
}

}  // namespace

double Counts::precision() const { return safeRatio(tp, tp + fp); }
double Counts::recall() const { return safeRatio(tp, tp + fn); }
double Counts::f1() const {
  const double p = precision();
  const double r = recall();
  return p + r > 0.0 ? 2.0 * p * r / (p + r) : 0.0;
}

bool liesOn(const WallFace& detection, const WallFace& wall, const WallRules& rules) {
  const Segment2 d = segmentOf(detection);
  const Segment2 w = segmentOf(wall);
  return lineAngleDeg(d, w) <= rules.max_angle_deg && meanDistanceToLine(d, w) <= rules.max_mean_distance_m &&
         overlapLength(d, w) >= rules.min_overlap_fraction * d.length();
}

bool facesCoincide(const WallFace& a, const WallFace& b, const WallRules& rules) {
  const Segment2 sa = segmentOf(a);
  const Segment2 sb = segmentOf(b);
  if (lineAngleDeg(sa, sb) > rules.face_max_angle_deg) return false;
  // Opposite faces of one thin wall are parallel and close: the normals tell them apart.
  if (a.normal.squaredNorm() > 0.0 && b.normal.squaredNorm() > 0.0 &&
      a.normal.dot(b.normal) < std::cos(rules.face_max_angle_deg * std::numbers::pi / 180.0)) {
    return false;
  }
  if (meanDistanceToLine(sa, sb) > rules.face_max_distance_m || meanDistanceToLine(sb, sa) > rules.face_max_distance_m) {
    return false;
  }
  return overlapLength(sa, sb) >= rules.face_min_overlap_fraction * std::min(sa.length(), sb.length());
}

WallEvaluation evaluateWalls(const std::vector<Wall>& ground_truth, const std::vector<Wall>& detected,
                             const std::vector<Eigen::Vector3d>& map_points, bool map_available,
                             const WallRules& rules) {
  WallEvaluation result;
  result.ground_truth_walls = ground_truth.size();
  result.map_support_checked = map_available;
  result.in_reference.assign(ground_truth.size(), false);
  std::vector<std::size_t> reference;      // visible, supported, not columns
  std::vector<std::size_t> other_walls;    // as-built walls outside the reference set, not columns
  std::vector<std::size_t> columns;
  for (std::size_t g = 0; g < ground_truth.size(); ++g) {
    const Wall& wall = ground_truth[g];
    if (wall.face.face_class == "column") {
      columns.push_back(g);
    } else if (wall.visible && (!map_available || isSupported(wall.face, map_points, rules))) {
      reference.push_back(g);
      result.in_reference[g] = true;
    } else {
      other_walls.push_back(g);
    }
  }
  result.reference_walls = reference.size();

  // Each confirmed detection goes to the reference wall it fits best; per wall, the closest one counts.
  result.detections.resize(detected.size());
  std::vector<std::optional<std::size_t>> representative(ground_truth.size());
  std::vector<double> representative_distance(ground_truth.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < detected.size(); ++k) {
    DetectionOutcome& outcome = result.detections[k];
    if (detected[k].state != "confirmed") continue;  // stays kTentative
    double distance = 0.0;
    if (const auto g = bestWall(detected[k].face, ground_truth, reference, rules, &distance)) {
      outcome.detection = DetectionStatus::kDuplicate;
      outcome.ground_truth = g;
      if (distance < representative_distance[*g]) {
        representative_distance[*g] = distance;
        representative[*g] = k;
      }
    } else if (const auto other = bestWall(detected[k].face, ground_truth, other_walls, rules, nullptr)) {
      outcome.detection = DetectionStatus::kIgnored;
      outcome.ground_truth = other;
    } else {
      outcome.detection = DetectionStatus::kFalsePositive;
      outcome.ground_truth = bestWall(detected[k].face, ground_truth, columns, rules, nullptr);
      ++result.detection.fp;
    }
  }
  for (std::size_t g : reference) {
    if (!representative[g]) {
      ++result.detection.fn;
      continue;
    }
    DetectionOutcome& outcome = result.detections[*representative[g]];
    outcome.detection = DetectionStatus::kTruePositive;
    ++result.detection.tp;
  }

  for (std::size_t k = 0; k < detected.size(); ++k) {
    DetectionOutcome& outcome = result.detections[k];
    if (outcome.detection == DetectionStatus::kTruePositive) {
      outcome.match = judgeMatch(detected[k], ground_truth[*outcome.ground_truth].plan_face, rules);
    } else if (outcome.detection == DetectionStatus::kFalsePositive) {
      outcome.match = judgeMatch(detected[k], std::nullopt, rules);
    } else {
      continue;
    }
    if (outcome.match == MatchStatus::kCorrect) ++result.matching.tp;
    if (outcome.match == MatchStatus::kWrong) ++result.matching.fp;
    if (outcome.match == MatchStatus::kMissed) ++result.matching.fn;
  }
  return result;
}

}  // namespace mvp::eval
