#include "eval/trajectory_evaluation.hpp"

#include <cstdio>

#include "core/error.hpp"
#include "eval/hilti_score.hpp"
#include "eval/pose_association.hpp"
#include "eval/rigid_alignment.hpp"

namespace mvp::eval {
namespace {

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", value);
  return text;
}

std::string timeSpan(double t0, double t1) {
  char text[96];
  std::snprintf(text, sizeof(text), "%.3f..%.3f s", t0, t1);
  return text;
}

std::string timeSpan(const std::vector<StampedPose>& poses) { return timeSpan(poses.front().t, poses.back().t); }

std::vector<StampedPose> insideWindow(const std::vector<StampedPose>& reference, const TrajectoryRules& rules,
                                      const std::string& reference_name) {
  if (!rules.window_s) return reference;
  const auto [t0, t1] = *rules.window_s;
  std::vector<StampedPose> inside;
  for (const StampedPose& pose : reference) {
    // From the first to the last frame the run was given (a microsecond for the stamps' rounding).
    if (pose.t >= t0 - 1e-6 && pose.t <= t1 + 1e-6) inside.push_back(pose);
  }
  if (inside.empty()) {
    throw Error(reference_name, "", "no reference pose inside the run's window " + timeSpan(t0, t1) +
                                        " (reference spans " + timeSpan(reference) + ")");
  }
  return inside;
}

}  // namespace

TrajectoryEvaluation evaluateTrajectory(const std::vector<StampedPose>& full_reference,
                                        const std::vector<StampedPose>& estimate, const TrajectoryRules& rules,
                                        const std::string& reference_name, const std::string& estimate_name) {
  if (full_reference.empty()) throw Error(reference_name, "", "the reference trajectory holds no pose");
  const std::vector<StampedPose> reference = insideWindow(full_reference, rules, reference_name);
  if (estimate.empty()) throw Error(estimate_name, "", "the estimated trajectory holds no pose");
  TrajectoryEvaluation result;
  result.rules = rules;
  result.reference_poses = reference.size();
  result.t_first_reference = reference.front().t;
  const std::size_t first = firstEvaluatedPose(reference, rules.skip_s);
  if (first == reference.size()) {
    throw Error(reference_name, "", "no reference pose after the first " + seconds(rules.skip_s) +
                                        ", which are not evaluated (reference spans " + timeSpan(reference) + ")");
  }
  result.t_first_evaluated = reference[first].t;
  result.evaluated_poses = reference.size() - first;

  const std::vector<PosePair> pairs = associateByTime(reference, estimate, rules.match_tolerance_s, first);
  if (pairs.empty()) {
    throw Error(estimate_name, "", "no pose within " + seconds(rules.match_tolerance_s) +
                                       " of an evaluated reference pose (estimate spans " + timeSpan(estimate) +
                                       ", evaluated reference " + timeSpan({reference[first], reference.back()}) + ")");
  }
  result.matched_poses = pairs.size();
  result.coverage = static_cast<double>(pairs.size()) / static_cast<double>(result.evaluated_poses);

  std::vector<Eigen::Vector3d> reference_positions;
  std::vector<Eigen::Vector3d> estimate_positions;
  std::vector<SE3> reference_poses;
  std::vector<SE3> estimate_poses;
  for (const PosePair& pair : pairs) {
    reference_poses.push_back(reference[pair.reference].pose);
    estimate_poses.push_back(estimate[pair.estimate].pose);
    reference_positions.push_back(reference_poses.back().translation());
    estimate_positions.push_back(estimate_poses.back().translation());
  }
  const std::optional<SE3> alignment = alignRigid(estimate_positions, reference_positions);
  if (!alignment) {
    throw Error(estimate_name, "", std::to_string(pairs.size()) +
                                       " matched poses do not determine the SLAM alignment (it needs 3 or more, "
                                       "not all on one line)");
  }
  result.T_reference_estimate = *alignment;

  std::vector<double> errors_2d;
  std::vector<double> errors_3d;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Eigen::Vector3d offset = estimate_positions[k] - reference_positions[k];
    const double error_2d = offset.head<2>().norm();
    const double error_3d = ((*alignment) * estimate_positions[k] - reference_positions[k]).norm();
    errors_2d.push_back(error_2d);
    errors_3d.push_back(error_3d);
    result.per_pose.push_back({reference[pairs[k].reference].t, error_2d, error_3d});
  }
  result.ape_2d = summarizeErrors(errors_2d);
  result.ape_3d = summarizeErrors(errors_3d);
  result.score_localization = runScore(errors_2d, result.coverage);
  result.score_slam = runScore(errors_3d, result.coverage);
  result.rpe = relativePoseError(reference_poses, estimate_poses, rules.rpe_delta_m);
  return result;
}

}  // namespace mvp::eval
