// The command line as a user meets it: help, list, one-line errors with non-zero exits.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/json_file.hpp"
#include "tests/support/hilti_bag.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/support/synthetic_dataset.hpp"

namespace mvp {
namespace {

using test::lineCount;
using test::runCli;
using Result = test::CliResult;

const std::string kConfig = std::string(MVP_SOURCE_DIR) + "/configs/dead_reckoning.yaml";

TEST(Cli, HelpListsTheSubcommands) {
  const Result result = runCli("--help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* name : {"simulate", "run", "eval", "plot", "floorplan", "list", "ablate", "vocabulary"}) {
    EXPECT_NE(result.output.find(std::string("  ") + name), std::string::npos) << name << "\n" << result.output;
  }
  for (const char* name : {"simulate", "run", "eval", "plot", "floorplan", "list", "convert", "submit", "ablate", "vocabulary"}) {
    EXPECT_EQ(runCli(std::string(name) + " --help").exit_code, 0) << name;
  }
}

TEST(Cli, ListPrintsTheRegisteredModules) {
  const Result result = runCli("list");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* name : {"asl_source", "imu_dead_reckoning", "trajectory_sink"}) {
    EXPECT_NE(result.output.find(name), std::string::npos) << result.output;
  }
}

// Bad configurations fail on one line naming the key, before the dataset is looked at: the dataset path
// given here does not exist, so any mention of it would mean the data was opened first.
class BadConfig : public ::testing::Test {
 protected:
  Result runWith(const std::string& yaml) {
    const std::string dir = test::scratchDir();
    std::ofstream(dir + "/bad.yaml") << yaml;
    return runCli("-q run --config " + dir + "/bad.yaml --dataset /nonexistent/dataset --out " + dir + "/run");
  }
  void expectOneLineError(const Result& result, const std::string& expected) {
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_EQ(lineCount(result.output), 1u) << result.output;
    EXPECT_NE(result.output.find(expected), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("/nonexistent/dataset"), std::string::npos) << result.output;
  }
};

TEST_F(BadConfig, UnknownTopLevelKey) {
  expectOneLineError(runWith("pipelin: {threads: 0}\nmodules:\n  - {name: s, type: asl_source}\n"),
                     "key pipelin: unknown key");
}

TEST_F(BadConfig, UnknownNestedKey) {
  expectOneLineError(
      runWith("modules:\n  - {name: s, type: asl_source, params: {decode_imgs: false}}\n"),
      "key modules[s].params.decode_imgs: unknown key");
}

TEST_F(BadConfig, UnknownModuleEntryKey) {
  expectOneLineError(runWith("modules:\n  - {name: s, type: asl_source, enabeld: true}\n"),
                     "key modules[s].enabeld: unknown key");
}

TEST_F(BadConfig, MissingRequiredKey) {
  expectOneLineError(runWith("modules:\n  - {name: s}\n"), "key modules[s].type: required key is missing");
}

TEST_F(BadConfig, WrongType) {
  expectOneLineError(runWith("pipeline: {threads: many}\nmodules:\n  - {name: s, type: asl_source}\n"),
                     "key pipeline.threads: expected an integer, got 'many'");
}

TEST_F(BadConfig, MissingProducer) {
  expectOneLineError(runWith("modules:\n  - {name: s, type: asl_source}\n  - {name: t, type: trajectory_sink}\n"),
                     "module 't' input 'pose' has no producer");
}

// `simulate --digest` prints, without writing anything, the digest a render of the same scenario carries.
TEST(Cli, SimulateDigestIsTheRendersDigest) {
  const std::string dir = test::scratchDir();
  const std::string scenarios = std::string(MVP_SOURCE_DIR) + "/configs/scenarios";
  std::ofstream(dir + "/tiny.yaml") << "base: " << scenarios << "/demo.yaml\nrig: {calibration: " << scenarios
                                    << "/demo_rig/imucam.yaml, imu: " << scenarios
                                    << "/demo_rig/imu.yaml, resolution_scale: 0.08}\nduration_s: 2.0\n";
  const Result digest = runCli("-q simulate --scenario " + dir + "/tiny.yaml --seed 3 --digest");
  ASSERT_EQ(digest.exit_code, 0) << digest.output;
  ASSERT_EQ(digest.output.size(), 9u) << digest.output;  // 8 hex digits and a newline
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "only the scenario file";
  const Result render = runCli("-q simulate --scenario " + dir + "/tiny.yaml --seed 3 --out " + dir + "/data");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  EXPECT_EQ(readJsonFile(dir + "/data/scenario.json")["digest"].get<std::string>() + "\n", digest.output);

  const Result no_out = runCli("-q simulate --scenario " + dir + "/tiny.yaml");
  EXPECT_EQ(no_out.exit_code, 1);
  EXPECT_EQ(lineCount(no_out.output), 1u) << no_out.output;
  EXPECT_NE(no_out.output.find("needs --out"), std::string::npos) << no_out.output;
  EXPECT_NE(runCli("-q simulate --scenario " + dir + "/tiny.yaml --digest --out " + dir + "/x").exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir + "/x"));
}

TEST(Cli, MissingDatasetIsAOneLineError) {
  const std::string dir = test::scratchDir();
  const Result result = runCli("-q run --config " + kConfig + " --dataset " + dir + "/absent --out " + dir + "/run");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(lineCount(result.output), 1u) << result.output;
  EXPECT_NE(result.output.find("dataset folder not found"), std::string::npos) << result.output;
}

TEST(Cli, CorruptImuRowIsAOneLineErrorNamingFileAndLine) {
  const std::string dir = test::scratchDir();
  test::SyntheticDatasetOptions options;
  options.duration_s = 1.0;
  test::writeSyntheticDataset(dir + "/data", options);
  {
    std::ofstream imu(dir + "/data/imu0/data.csv", std::ios::app);
    imu << "999999999999999,1,2\n";
  }
  const Result result = runCli("-q run --config " + kConfig + " --dataset " + dir + "/data --out " + dir + "/run");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(lineCount(result.output), 1u) << result.output;
  EXPECT_NE(result.output.find("imu0/data.csv, line"), std::string::npos) << result.output;
}

TEST(Cli, RunWritesTheRunFolder) {
  const std::string dir = test::scratchDir();
  test::SyntheticDatasetOptions options;
  options.duration_s = 6.0;
  test::writeSyntheticDataset(dir + "/data", options);
  const Result result = runCli("-q run --config " + kConfig + " --dataset " + dir + "/data --out " + dir + "/run");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  for (const char* file : {"trajectory.tum", "run.json", "config.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/run/" + file)) << file;
  }
}

// A run on the first seconds of a dataset says so in run.json (clip_s), and eval scores it on that clip:
// full coverage, where the whole reference would leave it under the Hilti 99 % bar.
TEST(Cli, AClippedRunIsEvaluatedOnItsClip) {
  const std::string dir = test::scratchDir();
  test::SyntheticDatasetOptions options;
  options.duration_s = 12.0;
  test::writeSyntheticDataset(dir + "/data", options);
  const std::string run = "-q run --config " + kConfig + " --dataset " + dir + "/data --out " + dir;
  ASSERT_EQ(runCli(run + "/whole").exit_code, 0);
  ASSERT_EQ(runCli(run + "/clip --set modules.source.params.duration_s=8").exit_code, 0);
  EXPECT_FALSE(readJsonFile(dir + "/whole/run.json").contains("clip_s"));
  const nlohmann::json clip = readJsonFile(dir + "/clip/run.json")["clip_s"];
  ASSERT_EQ(clip.size(), 2u);
  EXPECT_NEAR(clip[1].get<double>() - clip[0].get<double>(), 8.0, 0.05);
  const Result result = runCli("eval --dataset " + dir + "/data --run " + dir + "/clip");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("coverage 100.00%"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("of the run's clip"), std::string::npos) << result.output;
}

// The real-data path end to end: bag -> convert (with calibration) -> run -> submit.
TEST(Cli, ConvertRunAndSubmitABag) {
  const std::string dir = test::scratchDir();
  const std::string bag = test::writeHiltiBag(dir, "floor_1_2025-05-05_run_1", {.frames = 30});
  test::SyntheticDatasetOptions calib_only;
  calib_only.duration_s = 0.1;
  test::writeSyntheticDataset(dir + "/rig", calib_only);
  const std::string dataset = dir + "/data/floor_1_2025-05-05_run_1";
  Result result = runCli("-q convert --bag " + bag + " --out " + dataset + " --calib " + dir +
                         "/rig/calib/kalibr_imucam_chain.yaml");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(std::filesystem::exists(dataset + "/calib/kalibr_imu_chain.yaml"));
  result = runCli("-q run --config " + kConfig + " --dataset " + dataset + " --out " + dir + "/run");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = runCli("submit --runs " + dir + "/run --out " + dir + "/submission.zip");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/submission.zip"));
  EXPECT_EQ(runCli("-q convert --bag " + dir + "/nothing --out " + dir + "/x").exit_code, 1);
}

}  // namespace
}  // namespace mvp
