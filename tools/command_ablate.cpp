// `mvp_slam ablate`: every scenario x configuration x seed of a suite through the simulator, the pipeline
// and the evaluation, resumably, then the tables. The batch itself (cache, resume, workers, tables) is
// eval/batch; this file plugs the simulator and the pipeline into it.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "core/error.hpp"
#include "core/pipeline/run_pipeline.hpp"
#include "eval/batch/batch_runner.hpp"
#include "eval/batch/batch_tables.hpp"
#include "sim/simulation.hpp"
#include "tools/ablation_suite.hpp"
#include "tools/builtin_scenarios.hpp"
#include "tools/commands.hpp"

namespace fs = std::filesystem;

namespace mvp::tools {
namespace {

struct AblateArguments {
  std::string suite;
  std::vector<std::string> configs;
  std::vector<std::uint64_t> seeds;
  std::string out;
  std::string cache;
  std::size_t workers = 2;
};

// Outside the repository, shared by every batch of this user (datasets are keyed by their content).
std::string defaultCacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    return (fs::path(xdg) / "mvp-slam" / "datasets").string();
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return (fs::path(home) / ".cache" / "mvp-slam" / "datasets").string();
  }
  throw Error("--cache", "", "neither XDG_CACHE_HOME nor HOME is set: give the dataset cache folder");
}

// The cores are shared between the workers: a render of one job uses its share of them.
eval::RenderDataset simulator(const AblationSuite& suite, int render_threads) {
  std::map<std::string, std::string> paths;
  for (const SuiteScenario& scenario : suite.scenarios) paths[scenario.label] = scenario.path;
  return [paths, duration_s = suite.duration_s, render_threads](const std::string& label, std::uint64_t seed,
                                                                 const std::string& dataset_dir) {
    sim::SimulateOptions options;
    options.scenario = paths.at(label);
    options.out_dir = dataset_dir;
    options.seed = seed;
    options.duration_s = duration_s;
    options.threads = render_threads;
    sim::simulateToDataset(options);
  };
}

// Each run is single-threaded (pipeline.threads = 0, whatever the configuration says): the workers already
// use the cores, module threads on top would oversubscribe them, and single-threaded runs are reproducible.
eval::RunConfig pipeline(const std::vector<SuiteConfig>& configs) {
  std::map<std::string, std::string> paths;
  for (const SuiteConfig& config : configs) paths[config.label] = config.path;
  return [paths](const std::string& label, const std::string& dataset_dir, const std::string& run_dir) {
    RunOptions options;
    options.config_path = paths.at(label);
    options.dataset_dir = dataset_dir;
    options.output_dir = run_dir;
    options.overrides = {"pipeline.threads=0"};
    options.show_progress = false;
    runPipeline(options);
  };
}

int runAblation(const AblateArguments& arguments) {
  AblationSuite suite = loadAblationSuite(arguments.suite, builtinScenarioDir());
  if (!arguments.configs.empty()) suite.configs = resolveConfigs(arguments.configs, "", "--configs", "");
  if (suite.configs.empty()) throw Error(arguments.suite, "", "no configurations: give --configs or a 'configs' list");
  if (!arguments.seeds.empty()) suite.seeds = arguments.seeds;

  eval::BatchOptions options;
  options.out_dir = arguments.out;
  options.cache_dir = arguments.cache.empty() ? defaultCacheDir() : arguments.cache;
  options.workers = arguments.workers;
  options.evaluation.rules = suite.rules;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int render_threads = static_cast<int>(std::max<std::size_t>(1, cores / arguments.workers));

  const std::vector<eval::BatchJob> jobs = suiteJobs(suite);
  std::fprintf(stderr, "ablate: %zu jobs (%zu scenarios x %zu seeds x %zu configurations), datasets in %s\n",
               jobs.size(), suite.scenarios.size(), suite.seeds.size(), suite.configs.size(),
               options.cache_dir.c_str());
  const std::vector<eval::BatchResult> results =
      eval::runBatch(jobs, simulator(suite, render_threads), pipeline(suite.configs), options);
  eval::writeBatchTables(results, options.out_dir);

  std::size_t ran = 0, reused = 0, failed = 0, rendered = 0;
  for (const eval::BatchResult& result : results) {
    rendered += result.rendered ? 1 : 0;
    if (!result.error.empty()) {
      ++failed;
      std::fprintf(stderr, "ablate: %s failed: %s\n", eval::runKey(result.job).c_str(), result.error.c_str());
    } else {
      (result.reused ? reused : ran) += 1;
    }
  }
  std::fprintf(stderr, "ablate: %zu run, %zu reused, %zu failed; %zu datasets rendered\n", ran, reused, failed,
               rendered);
  std::printf("%s\n", (fs::path(options.out_dir) / "tables.md").string().c_str());
  return failed == 0 ? 0 : 1;
}

}  // namespace

Command addAblateCommand(CLI::App& app) {
  auto* command = app.add_subcommand("ablate", "run scenarios x configs x seeds of a suite and write the tables");
  auto arguments = std::make_shared<AblateArguments>();
  command->add_option("--suite", arguments->suite, "suite YAML (benchmarks/suites/*.yaml)")->required();
  command->add_option("--configs", arguments->configs, "pipeline YAMLs, comma-separated (default: the suite's list)")
      ->delimiter(',');
  command->add_option("--out", arguments->out, "folder for runs/ and tables.md, tables.json")->required();
  command->add_option("--cache", arguments->cache,
                      "rendered datasets (default: $XDG_CACHE_HOME/mvp-slam/datasets or ~/.cache/mvp-slam/datasets)");
  command->add_option("--workers", arguments->workers, "jobs run at once (default 2)")->check(CLI::PositiveNumber);
  command->add_option("--seeds", arguments->seeds, "seeds, comma-separated (default: the suite's list)")
      ->delimiter(',');
  return {command, [arguments] { return runAblation(*arguments); }};
}

}  // namespace mvp::tools
