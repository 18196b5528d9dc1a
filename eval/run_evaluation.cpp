#include "eval/run_evaluation.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/io/asl_dataset.hpp"
#include "core/io/json_file.hpp"
#include "core/pipeline/run_pipeline.hpp"
#include "eval/ply_points.hpp"
#include "eval/report_json.hpp"
#include "eval/wall_placement.hpp"

namespace fs = std::filesystem;

namespace mvp::eval {
namespace {

std::string existingOrEmpty(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec) ? path.string() : std::string();
}

EvaluationInputs resolveInputs(const EvaluationRequest& request, const std::optional<AslDataset>& dataset) {
  EvaluationInputs inputs;
  if (!request.reference_path.empty()) {
    inputs.reference = request.reference_path;
  } else if (dataset) {
    inputs.reference = dataset->path("groundtruth.tum");
    if (inputs.reference.empty()) throw Error(request.dataset_dir, "", "the dataset has no groundtruth.tum");
  } else {
    throw Error("eval", "", "no reference: give --dataset DIR (with groundtruth.tum) or --gt FILE.tum");
  }
  if (!request.estimate_path.empty()) {
    inputs.estimate = request.estimate_path;
  } else if (!request.run_dir.empty()) {
    if (!fs::is_directory(request.run_dir)) throw Error(request.run_dir, "", "run folder not found");
    inputs.estimate = (fs::path(request.run_dir) / "trajectory.tum").string();
  } else {
    throw Error("eval", "", "no estimate: give --run DIR (with trajectory.tum) or --est FILE.tum");
  }
  if (dataset) inputs.walls_gt = dataset->path("walls_gt.json");
  if (!request.walls_path.empty()) {
    if (!fs::exists(request.walls_path)) throw Error(request.walls_path, "", "walls file not found");
    inputs.walls = request.walls_path;
  }
  if (!request.run_dir.empty()) {
    if (request.walls_path.empty()) inputs.walls = existingOrEmpty(fs::path(request.run_dir) / "walls.json");
    inputs.map = existingOrEmpty(fs::path(request.run_dir) / "map.ply");
  }
  return inputs;
}

std::vector<StampedPose> readTrajectory(const std::string& path, const char* what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path, "", std::string(what) + " trajectory not found");
  return readTum(path);
}

// The window of the data a clipped run was given (run.json `clip_s`, written by asl_source), if any.
std::optional<std::array<double, 2>> runWindow(const std::string& run_dir) {
  if (run_dir.empty()) return std::nullopt;
  const fs::path run_json = fs::path(run_dir) / "run.json";
  std::error_code ec;
  if (!fs::exists(run_json, ec)) return std::nullopt;
  const nlohmann::json run = readJsonFile(run_json.string());
  if (!run.contains("clip_s")) return std::nullopt;
  const nlohmann::json& clip = run["clip_s"];
  if (!clip.is_array() || clip.size() != 2 || !clip[0].is_number() || !clip[1].is_number() ||
      clip[0].get<double>() > clip[1].get<double>()) {
    throw Error(run_json.string(), "clip_s", "is not a [first, last] pair of frame times in seconds");
  }
  return std::array<double, 2>{clip[0].get<double>(), clip[1].get<double>()};
}

}  // namespace

RunEvaluation evaluateRun(const EvaluationRequest& request) {
  std::optional<AslDataset> dataset;
  if (!request.dataset_dir.empty()) {
    if (!fs::is_directory(request.dataset_dir)) throw Error(request.dataset_dir, "", "dataset folder not found");
    dataset = AslDataset::open(request.dataset_dir);
  }
  RunEvaluation evaluation;
  evaluation.inputs = resolveInputs(request, dataset);
  evaluation.reference = readTrajectory(evaluation.inputs.reference, "reference");
  evaluation.estimate = readTrajectory(evaluation.inputs.estimate, "estimated");

  if (request.estimate_frame == EstimateFrame::kImu) {
    if (request.calibration_path.empty() && !dataset) {
      throw Error("--est-frame imu", "", "needs the rig: give --calib kalibr_imucam_chain.yaml or --dataset DIR");
    }
    const Rig rig = resolveRig(request.dataset_dir, request.calibration_path, "", "");
    evaluation.inputs.estimate_frame = EstimateFrame::kImu;
    evaluation.inputs.calibration =
        request.calibration_path.empty() ? dataset->calibDir() : request.calibration_path;
    evaluation.estimate = imuToCam0(evaluation.estimate, rig.camera(0).T_imu_cam, rig.camera(0).time_shift_s);
  }

  TrajectoryRules rules = request.rules;
  if (!rules.window_s) rules.window_s = runWindow(request.run_dir);
  evaluation.trajectory = evaluateTrajectory(evaluation.reference, evaluation.estimate, rules,
                                             evaluation.inputs.reference, evaluation.inputs.estimate);

  if (!evaluation.inputs.walls.empty()) {
    evaluation.detected_walls = readWallFile(evaluation.inputs.walls, WallFileKind::kDetected);
  }
  if (!evaluation.inputs.walls_gt.empty()) {
    evaluation.ground_truth_walls = readWallFile(evaluation.inputs.walls_gt, WallFileKind::kGroundTruth);
    const bool has_map = !evaluation.inputs.map.empty();
    const std::vector<Eigen::Vector3d> map_points =
        has_map ? readPlyPoints(evaluation.inputs.map) : std::vector<Eigen::Vector3d>{};
    evaluation.walls = evaluateWalls(evaluation.ground_truth_walls, evaluation.detected_walls, map_points, has_map);
    WallRules per_face;
    per_face.group_collinear_faces = false;
    evaluation.walls_per_face =
        evaluateWalls(evaluation.ground_truth_walls, evaluation.detected_walls, map_points, has_map, per_face);
    const bool stamped = std::any_of(evaluation.detected_walls.begin(), evaluation.detected_walls.end(),
                                     [](const Wall& w) { return w.reference_stamp_s.has_value(); });
    if (stamped) {
      const PlacedWalls placed = placeAtReferenceKeyframes(evaluation.detected_walls, evaluation.reference,
                                                           evaluation.estimate, request.rules.match_tolerance_s);
      evaluation.walls_at_keyframes = evaluateWalls(evaluation.ground_truth_walls, placed.walls, map_points, has_map);
      evaluation.walls_placed = placed.placed;
      evaluation.walls_not_placed = placed.not_placed;
    }
  }
  return evaluation;
}

nlohmann::json reportJson(const RunEvaluation& evaluation) {
  nlohmann::json report = trajectoryReportJson(evaluation.trajectory);
  if (evaluation.walls) {
    const nlohmann::json walls = wallReportJson(*evaluation.walls);
    for (const auto& [key, value] : walls.items()) report[key] = value;
  }
  if (evaluation.walls_per_face) report["wall_detection_per_face"] = wallReportJson(*evaluation.walls_per_face)["wall_detection"];
  if (evaluation.walls_at_keyframes) {
    const nlohmann::json walls = wallReportJson(*evaluation.walls_at_keyframes);
    nlohmann::json at_keyframes = walls["wall_detection"];
    at_keyframes["placed"] = evaluation.walls_placed;
    at_keyframes["not_placed"] = evaluation.walls_not_placed;
    report["wall_detection_at_keyframes"] = at_keyframes;
    report["wall_matching_at_keyframes"] = walls["wall_matching"];
  }
  report["inputs"] = {{"reference", evaluation.inputs.reference},
                      {"estimate", evaluation.inputs.estimate},
                      {"estimate_frame", estimateFrameName(evaluation.inputs.estimate_frame)},
                      {"calibration", evaluation.inputs.calibration},
                      {"walls_gt", evaluation.inputs.walls_gt},
                      {"walls", evaluation.inputs.walls},
                      {"map", evaluation.inputs.map}};
  return report;
}

std::string summaryLine(const RunEvaluation& evaluation) {
  const TrajectoryEvaluation& t = evaluation.trajectory;
  char text[512];
  std::snprintf(text, sizeof(text),
                "coverage %.2f%% (%zu/%zu poses%s) | Localization APE 2D %.3f m, score %.1f | SLAM APE 3D %.3f m, "
                "score %.1f",
                100.0 * t.coverage, t.matched_poses, t.evaluated_poses, t.rules.window_s ? " of the run's clip" : "",
                t.ape_2d.rmse, t.score_localization,
                t.ape_3d.rmse, t.score_slam);
  std::string line = text;
  if (t.rpe.translation_m.count > 0) {
    std::snprintf(text, sizeof(text), " | RPE/%.0fm %.3f m %.2f deg", t.rpe.delta_m, t.rpe.translation_m.rmse,
                  t.rpe.rotation_deg.rmse);
  } else {
    std::snprintf(text, sizeof(text), " | RPE/%.0fm n/a (shorter path)", t.rpe.delta_m);
  }
  line += text;
  if (evaluation.walls) {
    const WallEvaluation& w = *evaluation.walls;
    std::snprintf(text, sizeof(text), " | walls P/R/F1 detection %.2f/%.2f/%.2f, matching %.2f/%.2f/%.2f",
                  w.detection.precision(), w.detection.recall(), w.detection.f1(), w.matching.precision(),
                  w.matching.recall(), w.matching.f1());
    line += text;
  }
  if (evaluation.walls_at_keyframes) {
    const Counts& c = evaluation.walls_at_keyframes->detection;
    const Counts& m = evaluation.walls_at_keyframes->matching;
    std::snprintf(text, sizeof(text), " | at their keyframes %.2f/%.2f/%.2f, matching %.2f/%.2f/%.2f", c.precision(),
                  c.recall(), c.f1(), m.precision(), m.recall(), m.f1());
    line += text;
  }
  return line;
}

}  // namespace mvp::eval
