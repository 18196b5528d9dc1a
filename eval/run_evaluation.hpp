#pragma once
// `mvp_slam eval` without the command line: finds the inputs (a dataset + run folder, or two TUM files),
// converts an IMU-pose estimate to cam0, scores the trajectory and, when the dataset has walls_gt.json,
// the walls; builds report.json and the one-line summary.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/io/tum.hpp"
#include "eval/estimate_frame.hpp"
#include "eval/trajectory_evaluation.hpp"
#include "eval/wall_evaluation.hpp"
#include "eval/wall_file.hpp"

namespace mvp::eval {

struct EvaluationRequest {
  std::string dataset_dir;     // groundtruth.tum, walls_gt.json, calib/
  std::string run_dir;         // trajectory.tum, walls.json, map.ply
  std::string reference_path;  // overrides dataset_dir/groundtruth.tum
  std::string estimate_path;   // overrides run_dir/trajectory.tum
  std::string walls_path;      // overrides run_dir/walls.json (e.g. one variant of a wall ablation)
  EstimateFrame estimate_frame = EstimateFrame::kCam0;
  std::string calibration_path;  // Kalibr imucam file for --est-frame imu (else the dataset's calib/)
  TrajectoryRules rules;
};

struct EvaluationInputs {
  std::string reference;
  std::string estimate;
  EstimateFrame estimate_frame = EstimateFrame::kCam0;
  std::string calibration;  // empty unless the estimate was converted
  std::string walls_gt;     // empty when absent
  std::string walls;
  std::string map;
};

struct RunEvaluation {
  EvaluationInputs inputs;
  std::vector<StampedPose> reference;
  std::vector<StampedPose> estimate;  // cam0
  TrajectoryEvaluation trajectory;
  std::vector<Wall> ground_truth_walls;
  std::vector<Wall> detected_walls;
  std::optional<WallEvaluation> walls;  // when walls_gt.json exists
  // The same with every ground-truth face a wall of its own (the protocol before faces were grouped).
  std::optional<WallEvaluation> walls_per_face;
  // The same with each detection placed by the ground-truth pose of its reference keyframe (wall_placement.hpp),
  // when walls.json gives reference stamps.
  std::optional<WallEvaluation> walls_at_keyframes;
  std::size_t walls_placed = 0, walls_not_placed = 0;
};

// Throws mvp::Error naming the file for every missing or malformed input.
RunEvaluation evaluateRun(const EvaluationRequest& request);

nlohmann::json reportJson(const RunEvaluation& evaluation);
std::string summaryLine(const RunEvaluation& evaluation);

}  // namespace mvp::eval
