#pragma once
// Wall detection and wall-to-plan matching against the as-built walls (walls_gt.json), by the paper's
// protocol (docs/evaluation.md):
//  - walls: the ground truth lists faces, split wherever the plan's outline has a vertex (a wall with
//    pilasters is five faces); the paper counts walls. Non-column faces that face the same way, lie on
//    one line (within 0.25 m) and follow each other with gaps of at most 0.5 m (less than a door) form
//    one wall. `group_collinear_faces: false` scores every face on its own;
//  - reference set: ground-truth walls that are visible, not columns, and supported by the run's map
//    (at least 20 map points within 0.1 m, horizontally, of the wall's faces);
//  - detections: the run's confirmed walls (tentative and rejected ones are not detections);
//  - a detection lies on a ground-truth wall when their lines are within 10 degrees, its mean distance to
//    the line of a face of the wall is within 0.3 m, and at least 50 % of it projects onto such faces;
//  - detection TP: it lies on a reference wall; the best-fitting detection of each wall counts, the
//    others of that wall are duplicates (neither TP nor FP). FP: it lies on no ground-truth wall, or only
//    on columns. A detection on a ground-truth wall outside the reference set (not visible or not
//    supported) is ignored. FN: a reference wall with no detection;
//  - matching, over the TP detections and the FP ones: correct when the matched plan face coincides with
//    the wall's plan face (geometry, never ids), wrong when it does not (or the wall has no plan face, or
//    the detection is an FP), missed when a TP detection of a wall with a plan face has no match.
//    Precision = correct / (correct + wrong), recall = correct / (correct + missed).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "eval/wall_file.hpp"

namespace mvp::eval {

struct WallRules {
  std::size_t min_support_points = 20;
  double support_distance_m = 0.1;
  double max_angle_deg = 10.0;
  double max_mean_distance_m = 0.3;
  double min_overlap_fraction = 0.5;  // of the detection's length
  // Two plan faces coincide when they are parallel, on the same line and side and overlap this much
  // (of the shorter): generous enough for faces split or re-fitted differently by plan processing.
  double face_max_angle_deg = 5.0;
  double face_max_distance_m = 0.05;
  double face_min_overlap_fraction = 0.5;
  // Faces of one wall (see above).
  bool group_collinear_faces = true;
  double group_max_offset_m = 0.25;  // a pilaster's front face and the wall between them
  double group_max_gap_m = 0.5;      // a door (0.8 m and more) separates two walls
};

struct Counts {
  std::size_t tp = 0;
  std::size_t fp = 0;
  std::size_t fn = 0;
  // 0 when the denominator is 0.
  double precision() const;
  double recall() const;
  double f1() const;
};

enum class DetectionStatus { kTruePositive, kDuplicate, kFalsePositive, kIgnored, kTentative };
enum class MatchStatus { kNotJudged, kCorrect, kWrong, kMissed, kRightlyUnmatched };

struct DetectionOutcome {
  DetectionStatus detection = DetectionStatus::kTentative;
  MatchStatus match = MatchStatus::kNotJudged;
  std::optional<std::size_t> ground_truth;  // index of the ground-truth face it lies on (closest of its wall)
  // How far off that face it lies: its line's signed angle from the face's, and its mean offset along
  // the face's normal (positive in front of the face, the side it is seen from). Set with ground_truth.
  std::optional<double> angle_deg;
  std::optional<double> offset_m;
  // The same against the plan face it was matched to (confirmed detections with a plan face): what the
  // plan integration's correction acts on, as the as-built face and the fit are off it.
  std::optional<double> plan_angle_deg;
  std::optional<double> plan_offset_m;
};

// A reference wall no confirmed detection lies on, and what the run had of it.
struct MissedWall {
  std::vector<std::size_t> faces;  // indices into the ground truth
  double length_m = 0.0;           // its faces' lengths summed
  std::size_t unconfirmed = 0;     // tentative or rejected walls of walls.json that lie on it
};

struct WallEvaluation {
  std::size_t ground_truth_walls = 0;  // faces in walls_gt.json
  std::size_t reference_walls = 0;     // walls (groups of faces) in the reference set
  std::size_t reference_faces = 0;     // their faces
  bool map_support_checked = false;  // false when the run has no map: visible walls are then all kept
  Counts detection;
  Counts matching;
  std::vector<bool> in_reference;            // per ground-truth face: its wall is in the reference set
  std::vector<DetectionOutcome> detections;  // per detected wall, in file order
  std::vector<MissedWall> missed;            // the FN walls
};

// `map_points` empty with `map_available` false skips the support filter (reported as such).
WallEvaluation evaluateWalls(const std::vector<Wall>& ground_truth, const std::vector<Wall>& detected,
                             const std::vector<Eigen::Vector3d>& map_points, bool map_available,
                             const WallRules& rules = {});

// True when `detection` lies on `wall` by the rules above.
bool liesOn(const WallFace& detection, const WallFace& wall, const WallRules& rules);
// True when two plan faces coincide by the rules above.
bool facesCoincide(const WallFace& a, const WallFace& b, const WallRules& rules);

}  // namespace mvp::eval
