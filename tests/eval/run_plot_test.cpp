#include "eval/plot/run_plot.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "eval/plot/drawing.hpp"
#include "tests/eval/plot_test_scene.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp::eval {
namespace {

// Pixels of `image` within a small distance of colour `bgr`.
int countColour(const cv::Mat& image, const cv::Scalar& bgr) {
  cv::Mat mask;
  cv::inRange(image, bgr - cv::Scalar::all(12), bgr + cv::Scalar::all(12), mask);
  return cv::countNonZero(mask);
}

TEST(RunPlot, WritesAReadablePngOfASimulatedRun) {
  const std::string root = mvp::test::scratchDir();
  const test::PlotFolders folders = test::writePlotScene(root);
  const std::string out = root + "/plot.png";
  plotRun({folders.dataset, folders.run, out, false});
  const cv::Mat image = cv::imread(out, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 1760);
  EXPECT_GT(image.rows, 1000);  // map + two error panels
  EXPECT_FALSE(fs::exists(root + "/plot.tmp.png"));
  // Each element is there in its colour: ground truth, estimate, and the wall statuses.
  EXPECT_GT(countColour(image, cv::Scalar(40, 150, 20)), 500);   // ground truth
  EXPECT_GT(countColour(image, cv::Scalar(30, 60, 220)), 500);   // estimate
  EXPECT_GT(countColour(image, cv::Scalar(200, 110, 0)), 200);   // correct match (+ SLAM error curve)
  EXPECT_GT(countColour(image, cv::Scalar(180, 0, 200)), 200);   // wrong match
  EXPECT_GT(countColour(image, cv::Scalar(110, 110, 110)), 2000);  // plan walls
}

TEST(RunPlot, SceneFollowsThePlanSidecarAndTheEvaluation) {
  const std::string root = mvp::test::scratchDir();
  const test::PlotFolders folders = test::writePlotScene(root);
  const PlotScene scene = loadPlotScene({folders.dataset, folders.run, root + "/x.png", false});
  ASSERT_TRUE(scene.plan.has_value());
  EXPECT_EQ(scene.plan->origin, Eigen::Vector2d(-5.0, -4.0));
  ASSERT_TRUE(scene.trajectory.has_value());
  EXPECT_GT(scene.trajectory->ape_2d.rmse, 0.05);
  ASSERT_TRUE(scene.walls.has_value());
  EXPECT_EQ(scene.walls->detections[0].match, MatchStatus::kCorrect);
  EXPECT_EQ(scene.walls->detections[1].match, MatchStatus::kWrong);
  EXPECT_EQ(scene.walls->detections[2].match, MatchStatus::kMissed);
  EXPECT_EQ(scene.walls->detections[3].detection, DetectionStatus::kFalsePositive);
  EXPECT_TRUE(scene.initial_pose.has_value());
  // --aligned moves the estimate onto the ground truth.
  const PlotScene aligned = loadPlotScene({folders.dataset, folders.run, root + "/x.png", true});
  EXPECT_TRUE(aligned.estimate_aligned);
  EXPECT_NE(aligned.estimate.front().pose.translation(), scene.estimate.front().pose.translation());
}

TEST(RunPlot, WallsAreCutAtTheMapPanel) {
  const std::string root = mvp::test::scratchDir();
  const test::PlotFolders folders = test::writePlotScene(root);
  PlotScene scene = loadPlotScene({folders.dataset, folders.run, root + "/x.png", false});
  // A false wall from inside the plan to 50 m north of it: drawn up to the panel's top edge only.
  scene.detected_walls.push_back(test::detectedWall(test::face({0.0, 0.0}, {0.0, 50.0}, {1, 0}), std::nullopt));
  scene.walls->detections.push_back({DetectionStatus::kFalsePositive, MatchStatus::kRightlyUnmatched, std::nullopt});
  const cv::Mat image = renderRunPlot(scene);
  const cv::Scalar false_wall = draw::colour::kWallFalse;
  EXPECT_GT(countColour(image, false_wall), 200);
  EXPECT_EQ(countColour(image.rowRange(0, 95), false_wall), 0);  // the title band above the panel
}

TEST(RunPlot, WithoutGroundTruthDrawsTheEstimateOnly) {
  const std::string root = mvp::test::scratchDir();
  const test::PlotFolders folders = test::writePlotScene(root, false);
  fs::remove(folders.dataset + "/groundtruth.tum");
  const std::string out = root + "/plot.png";
  plotRun({folders.dataset, folders.run, out, false});
  const cv::Mat image = cv::imread(out, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_LT(image.rows, 1300);  // no error panels
  EXPECT_EQ(countColour(image, cv::Scalar(40, 150, 20)), 0);
  EXPECT_THROW(plotRun({folders.dataset, folders.run, out, true}), Error);  // --aligned needs ground truth
}

TEST(RunPlot, BadInputsNameTheFile) {
  const std::string root = mvp::test::scratchDir();
  const test::PlotFolders folders = test::writePlotScene(root);
  EXPECT_THROW(plotRun({root + "/none", folders.run, root + "/p.png", false}), Error);
  EXPECT_THROW(plotRun({folders.dataset, root + "/none", root + "/p.png", false}), Error);
  EXPECT_THROW(plotRun({folders.dataset, folders.run, root + "/p.unknown_extension", false}), Error);
  std::ofstream(folders.dataset + "/floorplan.png") << "not a png";
  try {
    plotRun({folders.dataset, folders.run, root + "/p.png", false});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.source(), folders.dataset + "/floorplan.png");
  }
}

}  // namespace
}  // namespace mvp::eval
