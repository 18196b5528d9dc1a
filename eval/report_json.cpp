#include "eval/report_json.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include "core/geometry/pose4dof.hpp"
#include "eval/hilti_score.hpp"

namespace mvp::eval {
namespace {

using nlohmann::json;

json statisticsJson(const ErrorStatistics& stats, const char* unit) {
  const std::string suffix = std::string("_") + unit;
  return {{"count", stats.count},
          {"rmse" + suffix, stats.rmse},
          {"mean" + suffix, stats.mean},
          {"median" + suffix, stats.median},
          {"max" + suffix, stats.max}};
}

json countsJson(const Counts& counts) {
  return {{"precision", counts.precision()}, {"recall", counts.recall()}, {"f1", counts.f1()},
          {"tp", counts.tp},                 {"fp", counts.fp},           {"fn", counts.fn}};
}

std::size_t countStatus(const WallEvaluation& evaluation, DetectionStatus status) {
  std::size_t count = 0;
  for (const DetectionOutcome& outcome : evaluation.detections) count += outcome.detection == status ? 1 : 0;
  return count;
}

json optionalJson(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

// Per detection its offsets (null where not measured), and the true positives' and the matched walls'
// absolute angles and offsets summarized: how well walls are measured, apart from whether they are found.
void addOffsets(const WallEvaluation& e, json* detection) {
  json offsets = json::array();
  std::vector<double> tp_angles, tp_offsets, plan_angles, plan_offsets;
  for (const DetectionOutcome& outcome : e.detections) {
    offsets.push_back({{"angle_deg", optionalJson(outcome.angle_deg)},
                       {"offset_m", optionalJson(outcome.offset_m)},
                       {"plan_angle_deg", optionalJson(outcome.plan_angle_deg)},
                       {"plan_offset_m", optionalJson(outcome.plan_offset_m)}});
    if (outcome.detection == DetectionStatus::kTruePositive && outcome.offset_m) {
      tp_angles.push_back(std::abs(*outcome.angle_deg));
      tp_offsets.push_back(std::abs(*outcome.offset_m));
    }
    if (outcome.plan_offset_m) {
      plan_angles.push_back(std::abs(*outcome.plan_angle_deg));
      plan_offsets.push_back(std::abs(*outcome.plan_offset_m));
    }
  }
  (*detection)["offsets"] = offsets;
  (*detection)["tp_angle"] = statisticsJson(summarizeErrors(tp_angles), "deg");
  (*detection)["tp_offset"] = statisticsJson(summarizeErrors(tp_offsets), "m");
  (*detection)["matched_plan_angle"] = statisticsJson(summarizeErrors(plan_angles), "deg");
  (*detection)["matched_plan_offset"] = statisticsJson(summarizeErrors(plan_offsets), "m");
}

const char* statusName(DetectionStatus status) {
  switch (status) {
    case DetectionStatus::kTruePositive: return "tp";
    case DetectionStatus::kDuplicate: return "duplicate";
    case DetectionStatus::kFalsePositive: return "fp";
    case DetectionStatus::kIgnored: return "ignored";
    case DetectionStatus::kTentative: return "tentative";
  }
  return "?";
}

const char* matchName(MatchStatus status) {
  switch (status) {
    case MatchStatus::kNotJudged: return "not_judged";
    case MatchStatus::kCorrect: return "correct";
    case MatchStatus::kWrong: return "wrong";
    case MatchStatus::kMissed: return "missed";
    case MatchStatus::kRightlyUnmatched: return "rightly_unmatched";
  }
  return "?";
}

}  // namespace

json trajectoryReportJson(const TrajectoryEvaluation& e) {
  const SE3& alignment = e.T_reference_estimate;
  const Eigen::Quaterniond& q = alignment.quaternion();
  const std::string rpe_prefix = "rpe_" + std::to_string(static_cast<int>(e.rpe.delta_m)) + "m";
  json report;
  report["coverage"] = e.coverage;
  report["ape_2d_rmse_m"] = e.ape_2d.rmse;
  report["ape_3d_rmse_m"] = e.ape_3d.rmse;
  report["score_localization"] = e.score_localization;
  report["score_slam"] = e.score_slam;
  // null, not 0, when the reference never travels that far: no drift measured is not zero drift.
  const bool has_rpe = e.rpe.translation_m.count > 0;
  report[rpe_prefix + "_trans_rmse_m"] = has_rpe ? json(e.rpe.translation_m.rmse) : json(nullptr);
  report[rpe_prefix + "_rot_rmse_deg"] = has_rpe ? json(e.rpe.rotation_deg.rmse) : json(nullptr);
  report["poses"] = {{"reference", e.reference_poses},
                     {"evaluated", e.evaluated_poses},
                     {"matched", e.matched_poses},
                     {"first_reference_t", e.t_first_reference},
                     {"first_evaluated_t", e.t_first_evaluated}};
  report["ape_2d"] = statisticsJson(e.ape_2d, "m");
  report["ape_3d"] = statisticsJson(e.ape_3d, "m");
  report["rpe"] = {{"delta_m", e.rpe.delta_m},
                   {"translation", statisticsJson(e.rpe.translation_m, "m")},
                   {"rotation", statisticsJson(e.rpe.rotation_deg, "deg")}};
  report["slam_alignment"] = {
      {"translation", {alignment.translation().x(), alignment.translation().y(), alignment.translation().z()}},
      {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}},
      {"yaw_deg", yawOf(q) * 180.0 / std::numbers::pi}};
  report["rules"] = {{"match_tolerance_s", e.rules.match_tolerance_s},
                     {"skipped_head_s", e.rules.skip_s},
                     {"min_coverage", kMinimumCoverage},
                     {"score_decay_per_m", kScoreDecayPerMetre}};
  if (e.rules.window_s) report["rules"]["window_s"] = *e.rules.window_s;
  return report;
}

json wallReportJson(const WallEvaluation& e) {
  json detection = countsJson(e.detection);
  detection["ground_truth_walls"] = e.ground_truth_walls;
  detection["reference_walls"] = e.reference_walls;
  detection["reference_faces"] = e.reference_faces;
  detection["map_support_checked"] = e.map_support_checked;
  detection["detections"] = e.detections.size();
  detection["duplicates"] = countStatus(e, DetectionStatus::kDuplicate);
  detection["ignored"] = countStatus(e, DetectionStatus::kIgnored);
  detection["tentative"] = countStatus(e, DetectionStatus::kTentative);
  json outcomes = json::array();  // per wall of walls.json, in file order
  for (const DetectionOutcome& outcome : e.detections) outcomes.push_back(statusName(outcome.detection));
  detection["outcomes"] = outcomes;
  json matches = json::array();  // the same walls' plan-match verdicts
  for (const DetectionOutcome& outcome : e.detections) matches.push_back(matchName(outcome.match));
  detection["match_outcomes"] = matches;
  addOffsets(e, &detection);
  json missed = json::array();  // per FN wall: its faces (positions in walls_gt.json), length, unconfirmed walls on it
  for (const MissedWall& m : e.missed) {
    json faces = json::array();
    for (std::size_t f : m.faces) faces.push_back(f);
    missed.push_back({{"faces", faces}, {"length_m", m.length_m}, {"unconfirmed_detections", m.unconfirmed}});
  }
  detection["missed"] = missed;
  return {{"wall_detection", detection}, {"wall_matching", countsJson(e.matching)}};
}

}  // namespace mvp::eval
