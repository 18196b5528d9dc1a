#include "eval/wall_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "eval/wall_geometry.hpp"

namespace mvp::eval {
namespace {

Segment2 segmentOf(const WallFace& face) { return {face.p0, face.p1}; }

// Faces of one wall, indices into the ground truth.
using FaceGroup = std::vector<std::size_t>;

// Whether face b continues face a: the same facing, on a's line, with a small gap along it.
bool continuesWall(const WallFace& a, const WallFace& b, const WallRules& rules) {
  const Segment2 sa = segmentOf(a), sb = segmentOf(b);
  if (lineAngleDeg(sa, sb) > rules.max_angle_deg) return false;
  if (a.normal.dot(b.normal) <= 0.0) return false;  // the two faces of a thin wall
  if (meanDistanceToLine(sb, sa) > rules.group_max_offset_m || meanDistanceToLine(sa, sb) > rules.group_max_offset_m) {
    return false;
  }
  const Eigen::Vector2d along = (sa.p1 - sa.p0).normalized();
  const double a0 = std::min(along.dot(sa.p0), along.dot(sa.p1)), a1 = std::max(along.dot(sa.p0), along.dot(sa.p1));
  const double b0 = std::min(along.dot(sb.p0), along.dot(sb.p1)), b1 = std::max(along.dot(sb.p0), along.dot(sb.p1));
  return std::max(a0, b0) - std::min(a1, b1) <= rules.group_max_gap_m;
}

// Connected components of `faces` under continuesWall (every face alone when grouping is off).
std::vector<FaceGroup> groupFaces(const std::vector<Wall>& ground_truth, const std::vector<std::size_t>& faces,
                                  const WallRules& rules) {
  std::vector<std::size_t> parent(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  if (rules.group_collinear_faces) {
    for (std::size_t i = 0; i < faces.size(); ++i) {
      for (std::size_t j = i + 1; j < faces.size(); ++j) {
        if (continuesWall(ground_truth[faces[i]].face, ground_truth[faces[j]].face, rules)) parent[root(j)] = root(i);
      }
    }
  }
  std::vector<FaceGroup> groups;
  std::vector<std::optional<std::size_t>> group_of(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    auto& g = group_of[root(i)];
    if (!g) {
      g = groups.size();
      groups.emplace_back();
    }
    groups[*g].push_back(faces[i]);
  }
  return groups;
}

bool isSupported(const std::vector<Wall>& ground_truth, const FaceGroup& wall, const std::vector<Eigen::Vector3d>& points,
                 const WallRules& rules) {
  std::size_t supporting = 0;
  for (const Eigen::Vector3d& p : points) {
    const bool near = std::any_of(wall.begin(), wall.end(), [&](std::size_t f) {
      return distanceToSegment(p.head<2>(), segmentOf(ground_truth[f].face)) <= rules.support_distance_m;
    });
    if (near && ++supporting >= rules.min_support_points) return true;
  }
  return false;
}

double safeRatio(std::size_t numerator, std::size_t denominator) {
  return denominator == 0 ? 0.0 : static_cast<double>(numerator) / static_cast<double>(denominator);
}

// Whether `detection` lies on the wall made of `faces`; when it does, the face it is closest to (mean
// distance to its line) and that distance.
std::optional<std::size_t> liesOnWall(const WallFace& detection, const std::vector<Wall>& ground_truth,
                                      const FaceGroup& faces, const WallRules& rules, double* distance,
                                      bool same_facing_only = false) {
  const Segment2 d = segmentOf(detection);
  double overlap = 0.0;
  std::optional<std::size_t> closest;
  double closest_distance = std::numeric_limits<double>::infinity();
  for (std::size_t f : faces) {
    const WallFace& face = ground_truth[f].face;
    if (same_facing_only && detection.normal.dot(face.normal) <= 0.0) continue;
    const Segment2 w = segmentOf(face);
    const double mean_distance = meanDistanceToLine(d, w);
    if (lineAngleDeg(d, w) > rules.max_angle_deg || mean_distance > rules.max_mean_distance_m) continue;
    overlap += overlapLength(d, w);
    if (mean_distance < closest_distance) {
      closest_distance = mean_distance;
      closest = f;
    }
  }
  if (!closest || overlap < rules.min_overlap_fraction * d.length()) return std::nullopt;
  if (distance) *distance = closest_distance;
  return closest;
}

// The wall among `walls` that `detection` lies on with the smallest mean distance: (wall, its face).
std::optional<std::pair<std::size_t, std::size_t>> bestWall(const WallFace& detection, const std::vector<Wall>& ground_truth,
                                                            const std::vector<FaceGroup>& walls, const WallRules& rules,
                                                            double* distance) {
  std::optional<std::pair<std::size_t, std::size_t>> best;
  double best_distance = std::numeric_limits<double>::infinity();
  // A detection faces the side it was seen from: of a thin wall's two faces, both within reach, it lies
  // on the one facing its way; on the other only when no face of its way is near.
  for (const bool same_facing_only : {true, false}) {
    if (same_facing_only && detection.normal.squaredNorm() == 0.0) continue;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      double d = 0.0;
      const auto face = liesOnWall(detection, ground_truth, walls[w], rules, &d, same_facing_only);
      if (face && d < best_distance) {
        best_distance = d;
        best = std::make_pair(w, *face);
      }
    }
    if (best) break;
  }
  if (distance) *distance = best_distance;
  return best;
}

MatchStatus judgeMatch(const Wall& detection, const std::vector<WallFace>& correct_faces, const WallRules& rules) {
  if (!detection.plan_face) return correct_faces.empty() ? MatchStatus::kRightlyUnmatched : MatchStatus::kMissed;
  for (const WallFace& face : correct_faces) {
    if (facesCoincide(*detection.plan_face, face, rules)) return MatchStatus::kCorrect;
  }
  return MatchStatus::kWrong;
}

// The detection's angle and offset from its ground-truth face and from its matched plan face.
void measureOffsets(const Wall& detection, const std::vector<Wall>& ground_truth, DetectionOutcome* outcome) {
  const Segment2 d = segmentOf(detection.face);
  if (outcome->ground_truth) {
    const WallFace& face = ground_truth[*outcome->ground_truth].face;
    outcome->angle_deg = signedLineAngleDeg(d, segmentOf(face));
    outcome->offset_m = meanOffsetAlong(d, segmentOf(face), face.normal);
  }
  if (detection.state == "confirmed" && detection.plan_face && detection.plan_face->normal.squaredNorm() > 0.0) {
    outcome->plan_angle_deg = signedLineAngleDeg(d, segmentOf(*detection.plan_face));
    outcome->plan_offset_m = meanOffsetAlong(d, segmentOf(*detection.plan_face), detection.plan_face->normal);
  }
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
  Wall single;
  single.face = wall;
  return liesOnWall(detection, {single}, {0}, rules, nullptr).has_value();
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
  FaceGroup columns, walls_faces;
  for (std::size_t g = 0; g < ground_truth.size(); ++g) {
    (ground_truth[g].face.face_class == "column" ? columns : walls_faces).push_back(g);
  }
  std::vector<FaceGroup> reference;    // visible, supported walls
  std::vector<FaceGroup> other_walls;  // as-built walls outside the reference set
  for (FaceGroup& wall : groupFaces(ground_truth, walls_faces, rules)) {
    const bool visible = std::any_of(wall.begin(), wall.end(), [&](std::size_t f) { return ground_truth[f].visible; });
    if (visible && (!map_available || isSupported(ground_truth, wall, map_points, rules))) {
      for (std::size_t f : wall) result.in_reference[f] = true;
      result.reference_faces += wall.size();
      reference.push_back(std::move(wall));
    } else {
      other_walls.push_back(std::move(wall));
    }
  }
  std::vector<FaceGroup> column_faces;
  for (std::size_t f : columns) column_faces.push_back({f});
  result.reference_walls = reference.size();

  // Each confirmed detection goes to the reference wall it fits best; per wall, the closest one counts.
  result.detections.resize(detected.size());
  std::vector<std::optional<std::size_t>> representative(reference.size());
  std::vector<double> representative_distance(reference.size(), std::numeric_limits<double>::infinity());
  std::vector<std::optional<std::size_t>> wall_of(detected.size());
  std::vector<std::optional<std::size_t>> other_wall_of(detected.size());  // an ignored detection's
  for (std::size_t k = 0; k < detected.size(); ++k) {
    DetectionOutcome& outcome = result.detections[k];
    if (detected[k].state != "confirmed") continue;  // stays kTentative
    double distance = 0.0;
    if (const auto best = bestWall(detected[k].face, ground_truth, reference, rules, &distance)) {
      outcome.detection = DetectionStatus::kDuplicate;
      outcome.ground_truth = best->second;
      wall_of[k] = best->first;
      if (distance < representative_distance[best->first]) {
        representative_distance[best->first] = distance;
        representative[best->first] = k;
      }
    } else if (const auto other = bestWall(detected[k].face, ground_truth, other_walls, rules, nullptr)) {
      outcome.detection = DetectionStatus::kIgnored;
      outcome.ground_truth = other->second;
      other_wall_of[k] = other->first;
    } else {
      outcome.detection = DetectionStatus::kFalsePositive;
      if (const auto column = bestWall(detected[k].face, ground_truth, column_faces, rules, nullptr)) {
        outcome.ground_truth = column->second;
      }
      ++result.detection.fp;
    }
  }
  // Where the unconfirmed walls lie, to tell a wall never fitted from one fitted but not confirmed.
  std::vector<std::size_t> unconfirmed_on(reference.size(), 0);
  for (const Wall& d : detected) {
    if (d.state == "confirmed") continue;
    if (const auto best = bestWall(d.face, ground_truth, reference, rules, nullptr)) ++unconfirmed_on[best->first];
  }
  for (std::size_t w = 0; w < reference.size(); ++w) {
    if (!representative[w]) {
      ++result.detection.fn;
      MissedWall missed{reference[w], 0.0, unconfirmed_on[w]};
      for (std::size_t f : reference[w]) missed.length_m += segmentOf(ground_truth[f].face).length();
      result.missed.push_back(std::move(missed));
      continue;
    }
    result.detections[*representative[w]].detection = DetectionStatus::kTruePositive;
    ++result.detection.tp;
  }

  const auto planFacesOf = [&](const FaceGroup& wall) {
    std::vector<WallFace> plan_faces;
    for (std::size_t f : wall) {
      if (ground_truth[f].plan_face) plan_faces.push_back(*ground_truth[f].plan_face);
    }
    return plan_faces;
  };
  for (std::size_t k = 0; k < detected.size(); ++k) {
    DetectionOutcome& outcome = result.detections[k];
    if (outcome.detection == DetectionStatus::kTruePositive) {
      outcome.match = judgeMatch(detected[k], planFacesOf(reference[*wall_of[k]]), rules);
    } else if (outcome.detection == DetectionStatus::kFalsePositive) {
      outcome.match = judgeMatch(detected[k], {}, rules);
    } else if (outcome.detection == DetectionStatus::kIgnored && detected[k].plan_face) {
      // Outside the detection scoring (a wall the map barely supports), but its match reached the
      // back-end: it is judged on the as-built wall it lies on. Left unmatched, it is not judged.
      outcome.match = judgeMatch(detected[k], planFacesOf(other_walls[*other_wall_of[k]]), rules);
    } else {
      continue;
    }
    if (outcome.match == MatchStatus::kCorrect) ++result.matching.tp;
    if (outcome.match == MatchStatus::kWrong) ++result.matching.fp;
    if (outcome.match == MatchStatus::kMissed) ++result.matching.fn;
  }
  for (std::size_t k = 0; k < detected.size(); ++k) measureOffsets(detected[k], ground_truth, &result.detections[k]);
  return result;
}

}  // namespace mvp::eval
