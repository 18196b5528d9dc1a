// `mvp_slam ablate` end to end through the real simulator, pipeline and evaluation: two tiny scenarios x
// two configurations x two seeds, an interrupted batch resumed, a changed scenario re-rendered, changed
// rules re-scored, a failing job, and the one-line errors of bad suite files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "core/io/json_file.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

using test::runCli;

const std::string kSource = MVP_SOURCE_DIR;
const std::string kConfigs = kSource + "/configs/dead_reckoning.yaml," + kSource +
                             "/configs/ablations/dead_reckoning_gravity_anchor.yaml";

// The demo site and a smaller one, at the lowest resolution and frame rate the simulator takes: the
// batch machinery is under test, not the images. The anchor comes 1 s after the first frame.
void writeScenarios(const std::string& dir) {
  const std::string common = "base: " + kSource + "/configs/scenarios/demo.yaml\n" +
                             "rig:\n  calibration: " + kSource +
                             "/configs/scenarios/demo_rig/imucam.yaml\n  imu: " + kSource +
                             "/configs/scenarios/demo_rig/imu.yaml\n"
                             "  resolution_scale: 0.06\n  camera_rate_hz: 5.0\n"
                             "init_pose_time_offset_s: 1.0\n";
  std::ofstream(dir + "/tiny_demo.yaml") << common << "trajectory:\n  tour: {standing_s: 1.0}\n";
  std::ofstream(dir + "/tiny_site.yaml") << common << "trajectory:\n  tour: {standing_s: 1.0, waypoints: 3}\n"
                                         << "floorplan:\n  generate: {seed: 3, width_m: 16.0, depth_m: 12.0}\n";
}

std::string writeSuite(const std::string& dir, const std::string& body) {
  std::ofstream(dir + "/suite.yaml") << body;
  return dir + "/suite.yaml";
}

const std::string kSuite =
    "scenarios: [tiny_demo.yaml, tiny_site.yaml]\nduration_s: 4.0\nseeds: [1, 2]\neval: {skipped_head_s: 1.0}\n";

// The cache's dataset folders (not its .locks folder).
std::vector<std::string> datasetFolders(const std::string& cache) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(cache)) {
    const std::string name = entry.path().filename().string();
    if (name.front() != '.') names.push_back(name);
  }
  return names;
}

// Modification times of every report.json (by run folder) and every finished dataset (by folder name).
std::map<std::string, fs::file_time_type> finishedFiles(const std::string& out, const std::string& cache) {
  std::map<std::string, fs::file_time_type> times;
  for (const auto& entry : fs::recursive_directory_iterator(out + "/runs")) {
    if (entry.path().filename() == "report.json") {
      times[fs::relative(entry.path().parent_path(), out).string()] = fs::last_write_time(entry.path());
    }
  }
  for (const std::string& dataset : datasetFolders(cache)) {
    times[dataset] = fs::last_write_time(fs::path(cache) / dataset / ".complete");
  }
  return times;
}

std::string datasetFolder(const std::string& cache, const std::string& scenario, int seed) {
  const std::regex pattern(scenario + "-[0-9a-f]{8}-seed" + std::to_string(seed));
  for (const std::string& name : datasetFolders(cache)) {
    if (std::regex_match(name, pattern)) return name;
  }
  return {};
}

TEST(Ablate, RunsTheSuiteResumesAndRedoesWhatChanged) {
  const std::string dir = test::scratchDir();
  writeScenarios(dir);
  const std::string suite = writeSuite(dir, kSuite);
  const std::string out = dir + "/out";
  const std::string cache = dir + "/cache";
  const std::string command =
      "-q ablate --suite " + suite + " --configs " + kConfigs + " --out " + out + " --cache " + cache;

  const test::CliResult first = runCli(command);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("8 run, 0 reused, 0 failed; 4 datasets rendered"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find(out + "/tables.md"), std::string::npos) << first.output;
  const nlohmann::json tables = readJsonFile(out + "/tables.json");
  ASSERT_EQ(tables["runs"].size(), 8u);
  for (const nlohmann::json& row : tables["runs"]) {
    EXPECT_EQ(row["error"], "") << row.dump();
    EXPECT_GT(row["coverage"].get<double>(), 0.99) << row.dump();
    EXPECT_TRUE(row["wall det. F1"].is_number()) << row.dump();  // the simulator writes walls_gt.json
  }
  ASSERT_EQ(tables["means"].size(), 2u);
  EXPECT_EQ(tables["means"][0]["config"], "dead_reckoning");
  EXPECT_EQ(tables["means"][0]["runs"], 4);
  // Without the plan's initial pose the trajectory is not in the plan frame.
  EXPECT_GT(tables["means"][1]["APE 2D [m]"].get<double>(), tables["means"][0]["APE 2D [m]"].get<double>() + 0.5);
  const std::string run = out + "/runs/tiny_site/dead_reckoning_gravity_anchor/seed2";
  for (const char* file : {"trajectory.tum", "run.json", "config.yaml", "report.json"}) {
    EXPECT_TRUE(fs::exists(run + "/" + file)) << file;
  }
  EXPECT_EQ(readJsonFile(run + "/report.json")["rules"]["skipped_head_s"], 1.0);
  std::ifstream markdown(out + "/tables.md");
  const std::string text{std::istreambuf_iterator<char>(markdown), {}};
  EXPECT_NE(text.find("| tiny_demo | dead_reckoning | 1 |"), std::string::npos) << text;

  // Interrupted: two runs never wrote report.json, one of them on a dataset that was never finished.
  const std::string lost_dataset = datasetFolder(cache, "tiny_site", 1);
  ASSERT_FALSE(lost_dataset.empty());
  const std::map<std::string, fs::file_time_type> before = finishedFiles(out, cache);
  ASSERT_EQ(before.size(), 12u);  // 8 reports, 4 datasets
  fs::remove(out + "/runs/tiny_demo/dead_reckoning/seed2/report.json");
  fs::remove(out + "/runs/tiny_site/dead_reckoning_gravity_anchor/seed1/report.json");
  fs::rename(cache + "/" + lost_dataset, cache + "/" + lost_dataset + ".partial");
  fs::remove(cache + "/" + lost_dataset + ".partial/.complete");

  const test::CliResult resumed = runCli(command);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("2 run, 6 reused, 0 failed; 1 datasets rendered"), std::string::npos) << resumed.output;
  const std::map<std::string, fs::file_time_type> after = finishedFiles(out, cache);
  ASSERT_EQ(after.size(), 12u);
  const std::set<std::string> redone{"runs/tiny_demo/dead_reckoning/seed2",
                                     "runs/tiny_site/dead_reckoning_gravity_anchor/seed1", lost_dataset};
  for (const auto& [name, time] : before) {
    if (redone.count(name)) continue;
    EXPECT_EQ(after.at(name), time) << name << " was redone";
  }
  EXPECT_EQ(readJsonFile(out + "/tables.json")["runs"].size(), 8u);

  // A changed scenario (here: the suite's duration) gets a new dataset, and the runs made from the old one
  // are redone, not reused.
  const std::string longer = std::regex_replace(kSuite, std::regex("duration_s: 4.0"), "duration_s: 4.5");
  writeSuite(dir, longer);
  const std::string seed1 = "-q ablate --suite " + suite + " --configs " + kSource +
                            "/configs/dead_reckoning.yaml --seeds 1 --out " + out + " --cache " + cache;
  const test::CliResult changed = runCli(seed1);
  ASSERT_EQ(changed.exit_code, 0) << changed.output;
  EXPECT_NE(changed.output.find("2 run, 0 reused, 0 failed; 2 datasets rendered"), std::string::npos) << changed.output;
  EXPECT_EQ(datasetFolders(cache).size(), 6u);
  EXPECT_EQ(readJsonFile(out + "/tables.json")["runs"].size(), 2u);

  // Changed scoring rules: the runs are redone on the cached datasets.
  writeSuite(dir, std::regex_replace(longer, std::regex("skipped_head_s: 1.0"), "skipped_head_s: 1.5"));
  const test::CliResult rescored = runCli(seed1);
  ASSERT_EQ(rescored.exit_code, 0) << rescored.output;
  EXPECT_NE(rescored.output.find("2 run, 0 reused, 0 failed; 0 datasets rendered"), std::string::npos)
      << rescored.output;
  EXPECT_EQ(readJsonFile(out + "/runs/tiny_site/dead_reckoning/seed1/report.json")["rules"]["skipped_head_s"], 1.5);
}

// A job that fails is a row with its error in the tables, one line on stderr and a non-zero exit; the
// other jobs are still run and scored.
TEST(Ablate, AFailingRunIsReportedAndTheOthersGoOn) {
  const std::string dir = test::scratchDir();
  writeScenarios(dir);
  std::ofstream(dir + "/broken.yaml") << "base: " << kSource << "/configs/dead_reckoning.yaml\npipelin: {threads: 0}\n";
  const std::string suite = writeSuite(dir, "scenarios: [tiny_demo.yaml]\nduration_s: 4.0\nseeds: [1]\n"
                                            "eval: {skipped_head_s: 1.0}\n"
                                            "configs: [" + kSource + "/configs/dead_reckoning.yaml, broken.yaml]\n");
  const test::CliResult result =
      runCli("-q ablate --suite " + suite + " --out " + dir + "/out --cache " + dir + "/cache");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("ablate: tiny_demo/broken/seed1 failed: " + dir + "/broken.yaml, key pipelin: "
                               "unknown key\n"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("1 run, 0 reused, 1 failed; 1 datasets rendered"), std::string::npos) << result.output;
  const nlohmann::json tables = readJsonFile(dir + "/out/tables.json");
  ASSERT_EQ(tables["runs"].size(), 2u);
  EXPECT_EQ(tables["runs"][0]["error"], "");
  EXPECT_NE(tables["runs"][1]["error"].get<std::string>().find("unknown key"), std::string::npos);
  EXPECT_TRUE(tables["runs"][1]["coverage"].is_null());
  EXPECT_FALSE(fs::exists(dir + "/out/runs/tiny_demo/broken/seed1/report.json"));
}

// A bad suite stops on one line naming the file and the problem, before anything is rendered or written.
class BadSuite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir();
    writeScenarios(dir_);
  }
  void expectOneLineError(const std::string& suite_body, const std::string& expected,
                          const std::string& configs = kConfigs) {
    const std::string suite = writeSuite(dir_, suite_body);
    const std::string config_option = configs.empty() ? "" : " --configs " + configs;
    const test::CliResult result =
        runCli("-q ablate --suite " + suite + config_option + " --out " + dir_ + "/out --cache " + dir_ + "/cache");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_EQ(test::lineCount(result.output), 1u) << result.output;
    EXPECT_NE(result.output.find(expected), std::string::npos) << result.output;
    EXPECT_FALSE(fs::exists(dir_ + "/out"));
    EXPECT_FALSE(fs::exists(dir_ + "/cache"));
  }
  std::string dir_;
};

TEST_F(BadSuite, UnknownKey) {
  expectOneLineError("scenarios: [tiny_demo.yaml]\nseeds: [1]\neval: {skiped_head_s: 1.0}\n",
                     "suite.yaml, key eval.skiped_head_s: unknown key");
}

TEST_F(BadSuite, MissingScenarioFile) {
  expectOneLineError("scenarios: [tiny_demo.yaml, missing.yaml]\nseeds: [1]\n",
                     "suite.yaml, key scenarios[1]: scenario file " + dir_ + "/missing.yaml does not exist");
}

TEST_F(BadSuite, UnknownBuiltinScenario) {
  expectOneLineError("scenarios: [no_such_scenario]\nseeds: [1]\n", "no built-in scenario 'no_such_scenario'");
}

TEST_F(BadSuite, BrokenScenarioFile) {
  std::ofstream(dir_ + "/typo.yaml") << "base: tiny_demo.yaml\nduration: 3.0\n";
  expectOneLineError("scenarios: [typo.yaml]\nseeds: [1]\n", "typo.yaml, key duration: unknown key");
}

TEST_F(BadSuite, EmptySeeds) {
  expectOneLineError("scenarios: [tiny_demo.yaml]\nseeds: []\n", "suite.yaml, key seeds: the list is empty");
}

TEST_F(BadSuite, MissingConfig) {
  expectOneLineError("scenarios: [tiny_demo.yaml]\nseeds: [1]\n",
                     "--configs: pipeline file /nonexistent/pipeline.yaml does not exist",
                     "/nonexistent/pipeline.yaml");
  expectOneLineError("scenarios: [tiny_demo.yaml]\nseeds: [1]\nconfigs: [missing.yaml]\n",
                     "suite.yaml, key configs: pipeline file " + dir_ + "/missing.yaml does not exist", "");
}

TEST_F(BadSuite, NoConfigurations) {
  expectOneLineError("scenarios: [tiny_demo.yaml]\nseeds: [1]\n", "no configurations", "");
}

TEST_F(BadSuite, TwoScenariosWithOneName) {
  fs::create_directories(dir_ + "/other");
  fs::copy_file(dir_ + "/tiny_demo.yaml", dir_ + "/other/tiny_demo.yaml");
  expectOneLineError("scenarios: [tiny_demo.yaml, other/tiny_demo.yaml]\nseeds: [1]\n",
                     "two scenarios are named 'tiny_demo'");
}

}  // namespace
}  // namespace mvp
