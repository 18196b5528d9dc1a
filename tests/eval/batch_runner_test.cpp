// The batch runner end to end with a fake renderer (the synthetic test dataset) and a fake pipeline (the
// ground truth plus an offset that depends on the configuration): two scenarios x two configs x two seeds.
#include "eval/batch/batch_runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "core/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/tum.hpp"
#include "eval/batch/batch_tables.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/support/synthetic_dataset.hpp"

namespace fs = std::filesystem;

namespace mvp::eval {
namespace {

struct Fakes {
  std::atomic<int> renders{0};
  std::atomic<int> runs{0};

  RenderDataset renderer() {
    return [this](const std::string& scenario, std::uint64_t seed, const std::string& dir) {
      ++renders;
      mvp::test::SyntheticDatasetOptions options;
      options.duration_s = scenario == "long" ? 12.0 : 8.0;
      options.t0 = 100.0 + static_cast<double>(seed);
      options.imu_rate_hz = 100.0;
      mvp::test::writeSyntheticDataset(dir, options);
    };
  }
  // "offset_<cm>.yaml" shifts the ground truth by that many centimetres in x; "broken.yaml" fails.
  RunConfig runner() {
    return [this](const std::string& config, const std::string& dataset_dir, const std::string& run_dir) {
      ++runs;
      if (config == "broken.yaml") throw Error(config, "", "this configuration always fails");
      const double offset_m = std::stod(config.substr(config.find('_') + 1)) / 100.0;
      std::vector<StampedPose> poses = readTum(dataset_dir + "/groundtruth.tum");
      for (StampedPose& pose : poses) pose.pose.translation().x() += offset_m;
      writeTum(run_dir + "/trajectory.tum", poses);
      nlohmann::json slam{{"time_to_metric_scale_s", 2.5 + offset_m},
                          {"time_to_imu_observed_scale_s", 6.5 + offset_m},
                          {"map_resets", 1},
                          {"maps_merged", 1},
                          {"loop_closing", {{"maps_merged", 2}}}};
      writeJsonFile(run_dir + "/run.json", nlohmann::json{{"modules", {{"slam", slam}}}});
    };
  }
};

BatchOptions optionsIn(const std::string& root, std::size_t workers) {
  BatchOptions options;
  options.out_dir = root + "/out";
  options.cache_dir = root + "/cache";
  options.workers = workers;
  return options;
}

TEST(BatchRunner, RendersOnceRunsAllAndResumes) {
  const std::string root = mvp::test::scratchDir();
  const BatchOptions options = optionsIn(root, 2);
  const auto jobs = expandSuite({"short", "long"}, {"offset_10.yaml", "offset_50.yaml"}, {1, 2});
  ASSERT_EQ(jobs.size(), 8u);
  Fakes fakes;
  const auto results = runBatch(jobs, fakes.renderer(), fakes.runner(), options);
  EXPECT_EQ(fakes.renders.load(), 4);  // one per scenario x seed, shared by both configs
  EXPECT_EQ(fakes.runs.load(), 8);
  for (const BatchResult& result : results) {
    ASSERT_TRUE(result.error.empty()) << result.error;
    EXPECT_FALSE(result.reused);
    const double expected = result.job.config == "offset_10.yaml" ? 0.1 : 0.5;
    EXPECT_NEAR(result.report["ape_2d_rmse_m"].get<double>(), expected, 1e-9);
    EXPECT_TRUE(fs::exists(result.run_dir + "/report.json"));
  }
  EXPECT_TRUE(fs::exists(root + "/cache/short-seed1/.complete"));
  int rendered = 0;
  for (const BatchResult& result : results) rendered += result.rendered ? 1 : 0;
  EXPECT_EQ(rendered, 4);

  // Interrupted: two runs were killed before writing report.json (short/seed2/offset_50 and
  // long/seed2/offset_50), and the render of long-seed2 never finished.
  ASSERT_EQ(runKey(results[3].job), "short/offset_50/seed2");
  ASSERT_EQ(runKey(results[7].job), "long/offset_50/seed2");
  fs::remove(results[3].run_dir + "/report.json");
  fs::remove(results[7].run_dir + "/report.json");
  fs::remove_all(root + "/cache/long-seed2");
  fs::create_directories(root + "/cache/long-seed2.partial");
  // A reused run's SLAM figures are read again from its run.json (a newer tool may report more).
  nlohmann::json rewritten = readJsonFile(results[0].run_dir + "/run.json");
  rewritten["modules"]["slam"]["maps_merged"] = 4;
  writeJsonFile(results[0].run_dir + "/run.json", rewritten);
  Fakes again;
  const auto resumed = runBatch(jobs, again.renderer(), again.runner(), options);
  EXPECT_EQ(again.renders.load(), 1);  // long-seed2 only
  EXPECT_EQ(again.runs.load(), 2);     // the two runs without report.json
  int reused = 0;
  for (const BatchResult& r : resumed) reused += r.reused ? 1 : 0;
  EXPECT_EQ(reused, 6);
  EXPECT_TRUE(resumed[0].reused);
  EXPECT_EQ(resumed[0].report["slam"]["maps_merged"], 4);
  EXPECT_EQ(resumed[0].report["slam"]["maps_merged_by_place"], 2);
  EXPECT_TRUE(resumed[7].rendered);  // the job that needed long-seed2 first
  EXPECT_EQ(resumed[7].report["job"]["dataset"], "long-seed2");

  writeBatchTables(resumed, options.out_dir);
  const nlohmann::json tables = readJsonFile(options.out_dir + "/tables.json");
  ASSERT_EQ(tables["runs"].size(), 8u);
  ASSERT_EQ(tables["means"].size(), 2u);
  EXPECT_EQ(tables["means"][0]["config"], "offset_10.yaml");
  EXPECT_EQ(tables["means"][0]["runs"], 4);
  EXPECT_NEAR(tables["means"][1]["APE 2D [m]"].get<double>(), 0.5, 1e-9);
  EXPECT_TRUE(tables["means"][0]["wall det. F1"].is_null());  // no walls_gt.json in these datasets
  // The SLAM's figures come from each run's run.json.
  EXPECT_NEAR(tables["means"][1]["metric scale [s]"].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(tables["means"][1]["IMU scale [s]"].get<double>(), 7.0, 1e-9);
  EXPECT_NEAR(tables["means"][1]["maps merged"].get<double>(), 1.0, 1e-9);
  const std::string markdown = batchTablesMarkdown(tables);
  EXPECT_NE(markdown.find("| short | offset_50.yaml | 2 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| offset_50.yaml | 4 |"), std::string::npos) << markdown;
  EXPECT_TRUE(fs::exists(options.out_dir + "/tables.md"));
}

TEST(BatchRunner, AFailingJobIsReportedAndRetriedLater) {
  const std::string root = mvp::test::scratchDir();
  const BatchOptions options = optionsIn(root, 2);
  const auto jobs = expandSuite({"short"}, {"offset_20.yaml", "broken.yaml"}, {7});
  Fakes fakes;
  const auto results = runBatch(jobs, fakes.renderer(), fakes.runner(), options);
  EXPECT_TRUE(results[0].error.empty());
  EXPECT_NE(results[1].error.find("always fails"), std::string::npos);
  EXPECT_TRUE(results[1].report.is_null());
  EXPECT_FALSE(fs::exists(results[1].run_dir + "/report.json"));
  Fakes again;
  runBatch(jobs, again.renderer(), again.runner(), options);
  EXPECT_EQ(again.runs.load(), 1);  // only the failed one
  const nlohmann::json tables = batchTablesJson(results);
  EXPECT_EQ(tables["means"][1]["runs"], 0);
  EXPECT_TRUE(tables["means"][1]["coverage"].is_null());
}

TEST(BatchRunner, AChangedScenarioIsRenderedAndRunAgain) {
  const std::string root = mvp::test::scratchDir();
  const BatchOptions options = optionsIn(root, 1);
  std::vector<BatchJob> jobs = expandSuite({"short"}, {"offset_10.yaml"}, {1});
  jobs[0].fingerprint = "0000aaaa";
  Fakes fakes;
  runBatch(jobs, fakes.renderer(), fakes.runner(), options);
  jobs[0].fingerprint = "1111bbbb";
  Fakes again;
  const auto results = runBatch(jobs, again.renderer(), again.runner(), options);
  EXPECT_EQ(again.renders.load(), 1);
  EXPECT_EQ(again.runs.load(), 1);
  EXPECT_FALSE(results[0].reused);
  EXPECT_EQ(results[0].report["job"]["dataset"], "short-1111bbbb-seed1");
  EXPECT_TRUE(fs::exists(root + "/cache/short-0000aaaa-seed1/.complete"));  // the old one is left alone
}

TEST(BatchRunner, AChangedConfigurationIsRunAgainOnTheCachedDataset) {
  const std::string root = mvp::test::scratchDir();
  const BatchOptions options = optionsIn(root, 1);
  std::vector<BatchJob> jobs = expandSuite({"short"}, {"offset_10.yaml"}, {1});
  jobs[0].run_fingerprint = "0000aaaa";
  Fakes fakes;
  runBatch(jobs, fakes.renderer(), fakes.runner(), options);
  Fakes same;
  EXPECT_TRUE(runBatch(jobs, same.renderer(), same.runner(), options)[0].reused);
  jobs[0].run_fingerprint = "1111bbbb";
  Fakes again;
  const auto results = runBatch(jobs, again.renderer(), again.runner(), options);
  EXPECT_EQ(again.renders.load(), 0);
  EXPECT_EQ(again.runs.load(), 1);
  EXPECT_EQ(results[0].report["job"]["run_fingerprint"], "1111bbbb");
}

// Two batches (two processes, in real use) sharing one cache: the second waits on the dataset's lock file
// while the first renders, then finds the dataset complete.
TEST(BatchRunner, TwoBatchesSharingACacheRenderADatasetOnce) {
  const std::string root = mvp::test::scratchDir();
  const auto jobs = expandSuite({"short"}, {"offset_10.yaml"}, {1});
  Fakes fakes;
  const RenderDataset slow_render = [&fakes](const std::string& scenario, std::uint64_t seed, const std::string& dir) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // long enough for the other batch to arrive
    fakes.renderer()(scenario, seed, dir);
  };
  BatchOptions options_a = optionsIn(root, 1);
  BatchOptions options_b = options_a;
  options_a.out_dir = root + "/out_a";
  options_b.out_dir = root + "/out_b";
  std::vector<BatchResult> first;
  std::vector<BatchResult> second;
  std::thread other([&] { first = runBatch(jobs, slow_render, fakes.runner(), options_a); });
  second = runBatch(jobs, slow_render, fakes.runner(), options_b);
  other.join();
  EXPECT_EQ(fakes.renders.load(), 1);
  EXPECT_TRUE(first[0].error.empty()) << first[0].error;
  EXPECT_TRUE(second[0].error.empty()) << second[0].error;
}

TEST(BatchRunner, ScoresWithTheGivenRules) {
  const std::string root = mvp::test::scratchDir();
  BatchOptions options = optionsIn(root, 1);
  options.evaluation.rules.skip_s = 2.0;
  Fakes fakes;
  const auto jobs = expandSuite({"short"}, {"offset_10.yaml"}, {1});
  const auto results = runBatch(jobs, fakes.renderer(), fakes.runner(), options);
  ASSERT_TRUE(results[0].error.empty()) << results[0].error;
  EXPECT_EQ(results[0].report["rules"]["skipped_head_s"], 2.0);
}

TEST(BatchJob, KeysAreFileNameSafe) {
  const BatchJob job{"configs/scenarios/two rooms.yaml", "configs/ablations/no_plan.yaml", 3, {}, {}};
  EXPECT_EQ(datasetKey(job), "two_rooms-seed3");
  EXPECT_EQ(runKey(job), "two_rooms/no_plan/seed3");
  BatchJob hashed = job;
  hashed.fingerprint = "0123abcd";
  EXPECT_EQ(datasetKey(hashed), "two_rooms-0123abcd-seed3");
  EXPECT_EQ(runKey(hashed), "two_rooms/no_plan/seed3");  // the runs' folders do not depend on it
}

}  // namespace
}  // namespace mvp::eval
