#include "floorplan/association_sequence_check.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/config/config.hpp"
#include "floorplan/raster_plan_loader.hpp"

namespace mvp {
namespace {

// Two rooms joined by a door and a corridor, 20 x 10 m at 2 cm/px, walked around.
FloorPlan site() {
  cv::Mat img(500, 1000, CV_8UC1, cv::Scalar(255));
  cv::rectangle(img, cv::Rect(20, 20, 960, 460), cv::Scalar(0), 15);
  cv::rectangle(img, cv::Rect(490, 20, 10, 180), cv::Scalar(0), cv::FILLED);
  cv::rectangle(img, cv::Rect(490, 300, 10, 180), cv::Scalar(0), cv::FILLED);
  cv::rectangle(img, cv::Rect(200, 150, 150, 12), cv::Scalar(0), cv::FILLED);
  cv::rectangle(img, cv::Rect(700, 330, 12, 100), cv::Scalar(0), cv::FILLED);
  return rasterPlanFromImage(img, 0.02, Eigen::Vector2d::Zero(), "site");
}

std::vector<TrajectorySample> loop() {
  std::vector<TrajectorySample> out;
  const Eigen::Vector2d corners[] = {{3, 2}, {17, 2}, {17, 8}, {3, 8}, {3, 2}};
  double t = 0;
  for (int k = 0; k + 1 < 5; ++k) {
    for (double s = 0; s < 1.0; s += 0.005) out.push_back({t += 0.03, corners[k] + s * (corners[k + 1] - corners[k])});
  }
  return out;
}

TEST(AssociationSequenceCheck, MatchesMostVisibleWallsCorrectly) {
  const FloorPlan plan = site();
  SequenceCheckOptions options;
  options.seed = 3;
  const SequenceCheckResult r = runAssociationSequenceCheck(plan, planDerivedSite(plan), loop(), AssociationParams{}, options);
  EXPECT_GT(r.detected, 8);
  EXPECT_GT(r.travelled_m, 35.0);
  EXPECT_GE(r.precision(), 0.9);
  EXPECT_GE(r.recall(), 0.7);
  EXPECT_EQ(r.detected, r.accepted + r.no_candidate + r.above_ceiling + r.runner_up + r.competitor + r.behind_opposed);
}

TEST(AssociationSequenceCheck, HugeDriftWithoutCorrectionLosesMatches) {
  const FloorPlan plan = site();
  SequenceCheckOptions options;
  options.drift_fraction = 0.2;
  options.correct_on_accept = false;
  const SequenceCheckResult drifted = runAssociationSequenceCheck(plan, planDerivedSite(plan), loop(), AssociationParams{}, options);
  const SequenceCheckResult clean = runAssociationSequenceCheck(plan, planDerivedSite(plan), loop(), AssociationParams{}, SequenceCheckOptions{});
  EXPECT_LT(drifted.correct, clean.correct);
  EXPECT_GT(drifted.max_drift_m, 3.0);
}

TEST(AssociationParams, ReadsOverridesAndRejectsBadValues) {
  const Config config = Config::fromString("w_angle: 3\ngate_d0_m: 0.5\n", "assoc.yaml");
  const AssociationParams p = AssociationParams::fromConfig(config.root());
  EXPECT_DOUBLE_EQ(p.w_angle, 3.0);
  EXPECT_DOUBLE_EQ(p.gate_d0_m, 0.5);
  EXPECT_DOUBLE_EQ(p.cap_exterior_m, 5.0);  // paper default kept
  EXPECT_NO_THROW(config.rejectUnusedKeys());
  const Config typo = Config::fromString("w_angel: 3\n", "assoc.yaml");
  AssociationParams::fromConfig(typo.root());
  EXPECT_THROW(typo.rejectUnusedKeys(), Error);
  EXPECT_THROW(AssociationParams::fromConfig(Config::fromString("l_min_m: 50\n", "a").root()), Error);
  EXPECT_THROW(AssociationParams::fromConfig(Config::fromString("runner_up_margin: 0.5\n", "a").root()), Error);
}

}  // namespace
}  // namespace mvp

namespace mvp {
namespace {

TEST(AssociationParams, ShippedConfigHoldsThePaperDefaults) {
  const Config config = Config::load(std::string(MVP_SOURCE_DIR) + "/configs/floorplan/association.yaml");
  const AssociationParams p = AssociationParams::fromConfig(config.root());
  config.rejectUnusedKeys();
  const AssociationParams defaults;
  EXPECT_EQ(p.w_angle, defaults.w_angle);
  EXPECT_EQ(p.cap_interior_m, defaults.cap_interior_m);
  EXPECT_EQ(p.ceiling_exterior, defaults.ceiling_exterior);
  EXPECT_EQ(p.competitor_distance_ratio, defaults.competitor_distance_ratio);
  EXPECT_EQ(p.initial_length_m, defaults.initial_length_m);
}

}  // namespace
}  // namespace mvp
