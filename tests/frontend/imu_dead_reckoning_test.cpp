// The dead-reckoning baseline on exact synthetic IMU data: with the true initial velocity it must follow
// the motion closely over +-5 s around the anchor (backwards and forwards), and every frame gets a pose.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/io/json_file.hpp"
#include "core/io/tum.hpp"
#include "core/pipeline/run_pipeline.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/support/synthetic_dataset.hpp"

namespace mvp {
namespace {

const std::string kConfig = std::string(MVP_SOURCE_DIR) + "/configs/dead_reckoning.yaml";

double maxPositionError(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& estimate) {
  EXPECT_EQ(truth.size(), estimate.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(truth.size(), estimate.size()); ++i) {
    EXPECT_NEAR(truth[i].t, estimate[i].t, 1e-9);
    worst = std::max(worst, (truth[i].pose.translation() - estimate[i].pose.translation()).norm());
  }
  return worst;
}

std::string velocityOverride(const Eigen::Vector3d& v) {
  char text[256];
  std::snprintf(text, sizeof(text), "modules.dead_reckoning.params.initial_velocity=[%.17g, %.17g, %.17g]", v.x(),
                v.y(), v.z());
  return text;
}

TEST(ImuDeadReckoning, FollowsExactImuBackwardsAndForwardsFromTheAnchor) {
  const std::string dir = test::scratchDir();
  test::SyntheticDatasetOptions options;
  const std::vector<StampedPose> truth = test::writeSyntheticDataset(dir + "/data", options);
  const double t_anchor = readTum(dir + "/data/init_pose.tum").front().t;

  RunOptions run;
  run.config_path = kConfig;
  run.dataset_dir = dir + "/data";
  run.output_dir = dir + "/run";
  run.show_progress = false;
  run.overrides = {velocityOverride(test::AnalyticMotion{}.velocity(t_anchor))};
  const nlohmann::json report = runPipeline(run);

  const std::vector<StampedPose> estimate = readTum(dir + "/run/trajectory.tum");
  EXPECT_LT(maxPositionError(truth, estimate), 0.005);  // 5 mm after 5 s of pure integration
  EXPECT_EQ(report["frames"].get<std::size_t>(), truth.size());
  EXPECT_EQ(report["initializer"], "none");
  EXPECT_GT(report["sequence_duration_s"].get<double>(), 9.9);
  EXPECT_GT(report["peak_rss_mb"].get<double>(), 0.0);
  // Per-module CPU time is that of the calling thread, so the modules' sum cannot exceed the process's.
  double module_cpu_s = 0.0;
  for (const auto& [name, module] : report["modules"].items()) {
    EXPECT_GE(module["cpu_s"].get<double>(), 0.0) << name;
    module_cpu_s += module["cpu_s"].get<double>();
  }
  EXPECT_GT(module_cpu_s, 0.0);
  EXPECT_LE(module_cpu_s, report["cpu_time_s"].get<double>() + 0.01);
  EXPECT_TRUE(std::filesystem::exists(dir + "/run/config.yaml"));
  EXPECT_EQ(readJsonFile(dir + "/run/run.json")["frames"], report["frames"]);
}

TEST(ImuDeadReckoning, ThreadedAndDeterministicModesAgree) {
  const std::string dir = test::scratchDir();
  test::SyntheticDatasetOptions options;
  options.duration_s = 6.0;
  test::writeSyntheticDataset(dir + "/data", options);
  RunOptions run;
  run.config_path = kConfig;
  run.dataset_dir = dir + "/data";
  run.show_progress = false;
  run.output_dir = dir + "/seq_a";
  runPipeline(run);
  run.output_dir = dir + "/seq_b";
  runPipeline(run);
  run.output_dir = dir + "/threaded";
  run.overrides = {"pipeline.threads=3"};
  runPipeline(run);
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string a = slurp(dir + "/seq_a/trajectory.tum");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, slurp(dir + "/seq_b/trajectory.tum"));  // bit-identical
  EXPECT_EQ(a, slurp(dir + "/threaded/trajectory.tum"));
}

TEST(ImuDeadReckoning, GravityAnchorWithoutInitPoseLevelsTheFirstFrame) {
  const std::string dir = test::scratchDir();
  test::SyntheticDatasetOptions options;
  options.duration_s = 2.0;
  options.write_init_pose = false;
  const std::vector<StampedPose> truth = test::writeSyntheticDataset(dir + "/data", options);
  RunOptions run;
  run.config_path = kConfig;
  run.dataset_dir = dir + "/data";
  run.output_dir = dir + "/run";
  run.show_progress = false;
  const nlohmann::json report = runPipeline(run);
  EXPECT_EQ(report["modules"]["dead_reckoning"]["anchor"], "gravity");
  const std::vector<StampedPose> estimate = readTum(dir + "/run/trajectory.tum");
  ASSERT_EQ(estimate.size(), truth.size());
  // The first cam0 pose sits at the IMU origin offset, levelled: its IMU z axis matches the true tilt
  // to within what the levelling window's motion allows.
  const Eigen::Vector3d z_true = truth.front().pose.rotation().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z_est = estimate.front().pose.rotation().transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_LT(std::acos(std::min(1.0, z_true.dot(z_est))), 0.05);
}

TEST(ImuDeadReckoning, RunsOnRealEurocImu) {
  MVP_SHARED_DATA_OR_SKIP(euroc, "euroc-v101-micro");
  const std::string dir = test::scratchDir();
  RunOptions run;
  run.config_path = kConfig;
  run.dataset_dir = euroc;
  run.output_dir = dir;
  run.show_progress = false;
  const nlohmann::json report = runPipeline(run);
  EXPECT_EQ(report["frames"].get<std::size_t>(), 30u);
  const std::vector<StampedPose> estimate = readTum(dir + "/trajectory.tum");
  EXPECT_EQ(estimate.size(), 30u);
  // 1.5 s of a slow flight: a levelled start at the origin does not run away.
  EXPECT_LT(estimate.back().pose.translation().norm(), 1.0);
}

}  // namespace
}  // namespace mvp
