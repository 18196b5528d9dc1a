// evaluateRun on dataset + run folders, on TUM files, and the pinned OpenVINS-vs-ground-truth numbers.
#include "eval/run_evaluation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iomanip>

#include "core/error.hpp"
#include "tests/eval/wall_test_support.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/support/synthetic_dataset.hpp"

namespace fs = std::filesystem;

namespace mvp::eval {
namespace {

struct Folders {
  std::string dataset;
  std::string run;
  std::vector<StampedPose> ground_truth;
};

// A synthetic dataset (20 s) and a run whose trajectory is the ground truth shifted 1 m in y.
Folders makeFolders() {
  Folders folders;
  const std::string root = mvp::test::scratchDir();
  folders.dataset = root + "/dataset";
  folders.run = root + "/run";
  mvp::test::SyntheticDatasetOptions options;
  options.duration_s = 20.0;
  options.imu_rate_hz = 100.0;  // evaluation reads no IMU
  folders.ground_truth = mvp::test::writeSyntheticDataset(folders.dataset, options);
  fs::create_directories(folders.run);
  std::vector<StampedPose> estimate = folders.ground_truth;
  for (StampedPose& pose : estimate) pose.pose.translation().y() += 1.0;
  writeTum(folders.run + "/trajectory.tum", estimate);
  return folders;
}

TEST(RunEvaluation, DatasetAndRunFolders) {
  const Folders folders = makeFolders();
  EvaluationRequest request;
  request.dataset_dir = folders.dataset;
  request.run_dir = folders.run;
  const RunEvaluation e = evaluateRun(request);
  EXPECT_DOUBLE_EQ(e.trajectory.coverage, 1.0);
  EXPECT_NEAR(e.trajectory.ape_2d.rmse, 1.0, 1e-9);
  EXPECT_NEAR(e.trajectory.ape_3d.rmse, 0.0, 1e-9);
  EXPECT_FALSE(e.walls.has_value());  // no walls_gt.json

  const nlohmann::json report = reportJson(e);
  for (const char* key : {"coverage", "ape_2d_rmse_m", "ape_3d_rmse_m", "score_localization", "score_slam",
                          "rpe_10m_trans_rmse_m", "rpe_10m_rot_rmse_deg", "poses", "slam_alignment", "inputs"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  EXPECT_FALSE(report.contains("wall_detection"));
  EXPECT_NEAR(report["score_localization"].get<double>(), 100.0 * std::exp(-0.46052), 1e-9);
  EXPECT_EQ(report["inputs"]["estimate_frame"], "cam0");
  const std::string summary = summaryLine(e);
  EXPECT_EQ(summary.find('\n'), std::string::npos);
  EXPECT_NE(summary.find("coverage 100.00%"), std::string::npos) << summary;
}

// A run given the first 10 s of the 20 s dataset (asl_source duration_s) writes clip_s into run.json:
// the reference after its last frame is not counted against its coverage.
TEST(RunEvaluation, AClippedRunIsScoredOnItsClip) {
  const Folders folders = makeFolders();
  const double t0 = folders.ground_truth.front().t;
  std::vector<StampedPose> clip;
  for (StampedPose pose : folders.ground_truth) {
    pose.pose.translation().y() += 1.0;
    if (pose.t <= t0 + 10.0) clip.push_back(pose);
  }
  writeTum(folders.run + "/trajectory.tum", clip);
  EvaluationRequest request;
  request.dataset_dir = folders.dataset;
  request.run_dir = folders.run;
  const double unclipped = evaluateRun(request).trajectory.coverage;
  EXPECT_LT(unclipped, 0.4);  // 5 of the 15 evaluated seconds
  std::ofstream(folders.run + "/run.json") << "{\"clip_s\": [" << std::setprecision(17) << t0 << ", "
                                           << clip.back().t << "]}";
  const RunEvaluation e = evaluateRun(request);
  EXPECT_DOUBLE_EQ(e.trajectory.coverage, 1.0);
  EXPECT_NEAR(e.trajectory.ape_2d.rmse, 1.0, 1e-9);
  EXPECT_GT(e.trajectory.score_localization, 0.0);
  EXPECT_TRUE(reportJson(e)["rules"].contains("window_s"));
  EXPECT_NE(summaryLine(e).find("of the run's clip"), std::string::npos) << summaryLine(e);

  std::ofstream(folders.run + "/run.json") << "{\"clip_s\": [5, 1]}";
  try {
    evaluateRun(request);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.source(), folders.run + "/run.json") << error.what();
  }
}

// Two ground-truth walls a (y = 0) and b (x = 0); the run detected a only.
struct WallFolders {
  Folders folders = makeFolders();
  WallFace a = test::face({0, 0}, {6, 0}, {0, 1});
  WallFace b = test::face({0, 2}, {0, 8}, {1, 0});
  WallFolders() {
    test::writeWalls(folders.dataset + "/walls_gt.json", {test::groundTruthWall(a), test::groundTruthWall(b)}, true);
    test::writeWalls(folders.run + "/walls.json", {test::detectedWall(test::face({0.5, 0.1}, {5, 0.1}, {0, 1}), a)},
                     false);
  }
};

TEST(RunEvaluation, WallsAreScoredWhenTheDatasetHasWallsGt) {
  const WallFolders w;
  const Folders& folders = w.folders;
  EvaluationRequest request;
  request.dataset_dir = folders.dataset;
  request.run_dir = folders.run;
  const nlohmann::json report = reportJson(evaluateRun(request));
  ASSERT_TRUE(report.contains("wall_detection"));
  EXPECT_EQ(report["wall_detection"]["tp"], 1);
  EXPECT_EQ(report["wall_detection"]["fn"], 1);
  EXPECT_FALSE(report.contains("wall_detection_at_keyframes"));  // walls.json gives no reference stamps
  EXPECT_EQ(report["wall_detection"]["map_support_checked"], false);  // the run has no map.ply
  EXPECT_DOUBLE_EQ(report["wall_detection"]["recall"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(report["wall_matching"]["precision"].get<double>(), 1.0);

  // With a map that supports only wall a, b leaves the reference set.
  std::ofstream ply(folders.run + "/map.ply");
  ply << "ply\nformat ascii 1.0\nelement vertex 25\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (int i = 0; i < 25; ++i) ply << 0.2 * i << " 0.05 1.0\n";
  ply.close();
  const nlohmann::json supported = reportJson(evaluateRun(request));
  EXPECT_EQ(supported["wall_detection"]["reference_walls"], 1);
  EXPECT_DOUBLE_EQ(supported["wall_detection"]["recall"].get<double>(), 1.0);
}

TEST(RunEvaluation, AnotherWallsFileReplacesTheRunsOwn) {
  const WallFolders w;
  const Folders& folders = w.folders;
  const WallFace& a = w.a;
  const WallFace& b = w.b;
  const std::string variant = folders.run + "/walls_variant.json";
  test::writeWalls(variant,
                   {test::detectedWall(test::face({0.5, 0.1}, {5, 0.1}, {0, 1}), a),
                    test::detectedWall(test::face({0.1, 2.5}, {0.1, 7}, {1, 0}), b)},
                   false);
  EvaluationRequest request;
  request.dataset_dir = folders.dataset;
  request.run_dir = folders.run;
  request.walls_path = variant;
  const nlohmann::json report = reportJson(evaluateRun(request));
  EXPECT_EQ(report["wall_detection"]["tp"], 2);
  EXPECT_EQ(report["inputs"]["walls"], variant);
  request.walls_path = folders.run + "/no_such_walls.json";
  EXPECT_THROW(evaluateRun(request), Error);
}

TEST(RunEvaluation, StampedWallsAreAlsoScoredAtTheirKeyframes) {
  const WallFolders w;
  const Folders& folders = w.folders;
  // Wall a as the run saw it: 1 m off, like the whole estimate. With its keyframe's stamp it is placed back.
  Wall drifted = test::detectedWall(test::face({0.5, 1.1}, {5, 1.1}, {0, 1}), w.a);
  drifted.reference_stamp_s = folders.ground_truth[folders.ground_truth.size() / 2].t;
  test::writeWalls(folders.run + "/walls.json", {drifted}, false);
  EvaluationRequest request;
  request.dataset_dir = folders.dataset;
  request.run_dir = folders.run;
  const RunEvaluation e = evaluateRun(request);
  const nlohmann::json report = reportJson(e);
  EXPECT_EQ(report["wall_detection"]["fp"], 1);
  ASSERT_TRUE(report.contains("wall_detection_at_keyframes"));
  EXPECT_EQ(report["wall_detection_at_keyframes"]["tp"], 1);
  EXPECT_EQ(report["wall_detection_at_keyframes"]["fp"], 0);
  EXPECT_EQ(report["wall_detection_at_keyframes"]["placed"], 1);
  // Its match to a is wrong where the drift left it, right where its keyframe saw it.
  EXPECT_EQ(report["wall_matching"]["fp"], 1);
  EXPECT_EQ(report["wall_matching_at_keyframes"]["tp"], 1);
  EXPECT_EQ(report["wall_matching_at_keyframes"]["fp"], 0);
  EXPECT_NE(summaryLine(e).find("at their keyframes 1.00/0.50/0.67, matching 1.00/1.00"), std::string::npos)
      << summaryLine(e);
}

TEST(RunEvaluation, ImuEstimateIsConvertedThroughTheDatasetRig) {
  const Folders folders = makeFolders();
  // The ground truth as IMU poses: T_world_imu = T_world_cam0 * inv(T_imu_cam0).
  std::vector<StampedPose> imu_poses;
  for (const StampedPose& pose : folders.ground_truth) {
    imu_poses.push_back({pose.t, pose.pose * mvp::test::syntheticT_imu_cam(0).inverse()});
  }
  writeTum(folders.run + "/imu.tum", imu_poses);
  EvaluationRequest request;
  request.dataset_dir = folders.dataset;
  request.estimate_path = folders.run + "/imu.tum";
  request.estimate_frame = EstimateFrame::kImu;
  const RunEvaluation e = evaluateRun(request);
  EXPECT_NEAR(e.trajectory.ape_2d.max, 0.0, 1e-9);
  EXPECT_NEAR(e.trajectory.ape_3d.max, 0.0, 1e-9);
  EXPECT_EQ(reportJson(e)["inputs"]["estimate_frame"], "imu");
  // Read as cam0 it is off by the lever arm (about 3 cm).
  request.estimate_frame = EstimateFrame::kCam0;
  EXPECT_GT(evaluateRun(request).trajectory.ape_2d.rmse, 0.01);
}

TEST(RunEvaluation, MissingInputsNameTheFile) {
  const Folders folders = makeFolders();
  const auto expect_source = [](const EvaluationRequest& request, const std::string& source) {
    try {
      evaluateRun(request);
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.source(), source) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  EvaluationRequest request;
  request.dataset_dir = folders.dataset;
  request.run_dir = folders.dataset;  // a folder without trajectory.tum
  expect_source(request, folders.dataset + "/trajectory.tum");
  request.run_dir = folders.run;
  request.reference_path = folders.run + "/none.tum";
  expect_source(request, folders.run + "/none.tum");
  // A malformed TUM line.
  std::ofstream(folders.run + "/bad.tum") << "100.0 1 2 3 0 0 0\n";
  request.reference_path = folders.run + "/bad.tum";
  expect_source(request, folders.run + "/bad.tum");
  // An empty estimate.
  std::ofstream(folders.run + "/empty.tum") << "# nothing\n";
  request.reference_path.clear();
  request.estimate_path = folders.run + "/empty.tum";
  expect_source(request, folders.run + "/empty.tum");
  // imu without a rig.
  EvaluationRequest files;
  files.reference_path = folders.dataset + "/groundtruth.tum";
  files.estimate_path = folders.run + "/trajectory.tum";
  files.estimate_frame = EstimateFrame::kImu;
  expect_source(files, "--est-frame imu");
  expect_source(EvaluationRequest{}, "eval");
}

// OpenVINS (IMU pose, its own frame) on floor_1_2025-05-05_run_1 against the LiDAR ground truth. The values
// were checked by tests/eval/reference_check.py (stdlib Python, Horn's quaternion alignment):
// evaluated 3773, matched 3772, coverage 0.999735, SLAM APE RMSE 0.287256 m, score 88.7157.
TEST(RunEvaluation, OpenVinsAgainstGroundTruthFloor1) {
  MVP_SHARED_DATA_OR_SKIP(gt, "hilti2026/groundtruth/floor_1_2025-05-05_run_1.txt");
  MVP_SHARED_DATA_OR_SKIP(est, "hilti2026-floor1-dxf/openvins_floor_1_2025-05-05_run_1_odom.txt");
  MVP_SHARED_DATA_OR_SKIP(calib, "hilti2026/calibration/kalibr_imucam_chain.yaml");
  EvaluationRequest request;
  request.reference_path = gt;
  request.estimate_path = est;
  request.estimate_frame = EstimateFrame::kImu;
  request.calibration_path = calib;
  const RunEvaluation e = evaluateRun(request);
  EXPECT_EQ(e.trajectory.reference_poses, 3923u);
  EXPECT_EQ(e.trajectory.evaluated_poses, 3773u);
  EXPECT_EQ(e.trajectory.matched_poses, 3772u);  // one reference pose falls in a 67 ms gap of the estimate
  EXPECT_NEAR(e.trajectory.coverage, 3772.0 / 3773.0, 1e-12);
  EXPECT_NEAR(e.trajectory.ape_3d.rmse, 0.287256, 5e-6);
  EXPECT_NEAR(e.trajectory.score_slam, 88.7157, 5e-4);
  // Its own world frame is not the plan's: the Localization task is lost.
  EXPECT_NEAR(e.trajectory.ape_2d.rmse, 40.0156, 5e-4);
  EXPECT_LT(e.trajectory.score_localization, 1.0);
}

}  // namespace
}  // namespace mvp::eval
