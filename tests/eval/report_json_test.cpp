#include "eval/report_json.hpp"

#include <gtest/gtest.h>

#include "tests/eval/test_trajectories.hpp"

namespace mvp::eval {
namespace {

TEST(ReportJson, ContractKeysAndRpeNullOnAShortPath) {
  const auto gt = test::loopTrajectory(1000.0, 60.0, 30.0);  // about 48 m of path
  const nlohmann::json report = trajectoryReportJson(evaluateTrajectory(gt, gt, {}, "gt", "est"));
  for (const char* key : {"coverage", "ape_2d_rmse_m", "ape_3d_rmse_m", "score_localization", "score_slam"}) {
    EXPECT_TRUE(report[key].is_number()) << key;
  }
  EXPECT_NEAR(report["rpe_10m_trans_rmse_m"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(report["rules"]["match_tolerance_s"], 0.05);
  EXPECT_EQ(report["poses"]["evaluated"], 1801 - 150);

  TrajectoryRules long_delta;
  long_delta.rpe_delta_m = 1000.0;  // farther than the run goes
  const nlohmann::json short_path = trajectoryReportJson(evaluateTrajectory(gt, gt, long_delta, "gt", "est"));
  EXPECT_TRUE(short_path["rpe_1000m_trans_rmse_m"].is_null());
}

TEST(ReportJson, WallCountsAndRatios) {
  WallEvaluation walls;
  walls.detection = {3, 1, 2};
  walls.matching = {2, 0, 1};
  walls.missed = {{{4, 5}, 6.5, 1}};
  const nlohmann::json report = wallReportJson(walls);
  ASSERT_EQ(report["wall_detection"]["missed"].size(), 1u);
  EXPECT_EQ(report["wall_detection"]["missed"][0]["faces"], nlohmann::json({4, 5}));
  EXPECT_DOUBLE_EQ(report["wall_detection"]["missed"][0]["length_m"].get<double>(), 6.5);
  EXPECT_EQ(report["wall_detection"]["missed"][0]["unconfirmed_detections"], 1);
  EXPECT_EQ(report["wall_detection"]["tp"], 3);
  EXPECT_DOUBLE_EQ(report["wall_detection"]["precision"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(report["wall_detection"]["recall"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(report["wall_matching"]["recall"].get<double>(), 2.0 / 3.0);
}

TEST(ReportJson, WallOffsetsPerDetectionAndSummarized) {
  WallEvaluation walls;
  DetectionOutcome tp{DetectionStatus::kTruePositive, MatchStatus::kCorrect, 0, -2.0, -0.1, 1.0, 0.3};
  DetectionOutcome second{DetectionStatus::kTruePositive, MatchStatus::kMissed, 1, 1.0, 0.2};
  DetectionOutcome fp{DetectionStatus::kFalsePositive, MatchStatus::kWrong, std::nullopt};
  fp.plan_angle_deg = 4.0;
  fp.plan_offset_m = -0.5;
  walls.detections = {tp, second, fp};
  const nlohmann::json detection = wallReportJson(walls)["wall_detection"];
  ASSERT_EQ(detection["offsets"].size(), 3u);
  EXPECT_DOUBLE_EQ(detection["offsets"][0]["offset_m"].get<double>(), -0.1);
  EXPECT_TRUE(detection["offsets"][1]["plan_offset_m"].is_null());
  EXPECT_TRUE(detection["offsets"][2]["angle_deg"].is_null());
  EXPECT_EQ(detection["tp_offset"]["count"], 2);
  EXPECT_DOUBLE_EQ(detection["tp_offset"]["mean_m"].get<double>(), 0.15);  // of the absolute offsets
  EXPECT_DOUBLE_EQ(detection["tp_angle"]["max_deg"].get<double>(), 2.0);
  EXPECT_EQ(detection["matched_plan_offset"]["count"], 2);  // the FP's wrong match counts too
  EXPECT_DOUBLE_EQ(detection["matched_plan_offset"]["max_m"].get<double>(), 0.5);
  EXPECT_EQ(detection["outcomes"], nlohmann::json({"tp", "tp", "fp"}));
  EXPECT_EQ(detection["match_outcomes"], nlohmann::json({"correct", "missed", "wrong"}));
}

}  // namespace
}  // namespace mvp::eval
