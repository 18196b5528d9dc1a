#pragma once
// Scores an estimated cam0 trajectory against the reference by the Hilti 2026 rules:
//  - reference poses in the first 5 s (counted from the first reference pose) are not evaluated;
//  - of a run given only a window of the data (a clip), only the reference poses inside it count;
//  - each evaluated reference pose is paired with an estimated pose within 0.05 s (pose_association.hpp);
//    coverage = paired / evaluated reference poses, and a coverage below 99 % scores 0;
//  - Localization: 2D position error in the plan frame, no alignment, z ignored;
//  - SLAM: 3D position error after a rigid SE3 alignment without scale of the paired positions;
//  - score = mean over paired poses of min(100, 100 exp(-0.46052 err)).
// Plus the RPE per 10 m of travelled reference path.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/se3.hpp"
#include "core/io/tum.hpp"
#include "eval/error_statistics.hpp"
#include "eval/relative_pose_error.hpp"

namespace mvp::eval {

struct TrajectoryRules {
  double match_tolerance_s = 0.05;
  double skip_s = 5.0;
  double rpe_delta_m = 10.0;
  // The run's first and last camera frame when it was given a clip of the data (run.json `clip_s`):
  // the reference outside it, which the run never saw, is left out (the skipped head counts from it).
  std::optional<std::array<double, 2>> window_s;
};

struct PoseError {
  double t = 0.0;         // reference stamp, seconds
  double error_2d = 0.0;  // plan frame, no alignment, metres
  double error_3d = 0.0;  // after the SLAM alignment, metres
};

struct TrajectoryEvaluation {
  TrajectoryRules rules;
  std::size_t reference_poses = 0;  // all poses of the reference file (inside the window, if any)
  std::size_t evaluated_poses = 0;  // after the skipped head
  std::size_t matched_poses = 0;
  double coverage = 0.0;
  double t_first_reference = 0.0;
  double t_first_evaluated = 0.0;
  ErrorStatistics ape_2d;
  ErrorStatistics ape_3d;
  double score_localization = 0.0;
  double score_slam = 0.0;
  SE3 T_reference_estimate;  // the SLAM alignment
  RelativePoseError rpe;
  std::vector<PoseError> per_pose;  // one per matched pose, in time order
};

// `reference_name` and `estimate_name` (file paths) go into the errors: empty trajectories, nothing left
// after the skip, no pose pairs within the tolerance, or too few / collinear pairs for the alignment.
TrajectoryEvaluation evaluateTrajectory(const std::vector<StampedPose>& reference,
                                        const std::vector<StampedPose>& estimate, const TrajectoryRules& rules,
                                        const std::string& reference_name, const std::string& estimate_name);

}  // namespace mvp::eval
