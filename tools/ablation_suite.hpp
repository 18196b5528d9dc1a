#pragma once
// An ablation suite file (docs/evaluation.md, `mvp_slam ablate`): the scenarios, seeds, default pipeline
// configurations and scoring rules of a batch. Read with checked keys (unknown keys are errors); relative
// paths resolve against the suite file's folder, bare names are built-in scenarios.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eval/batch/batch_job.hpp"
#include "eval/trajectory_evaluation.hpp"

namespace mvp::tools {

struct SuiteScenario {
  std::string label;        // file stem: the runs' folder and the tables' row name
  std::string path;         // the scenario YAML
  std::string fingerprint;  // hash of the effective scenario YAML (base files merged) and the suite's overrides
};

struct SuiteConfig {
  std::string label;        // file stem
  std::string path;         // the pipeline YAML
  std::string fingerprint;  // hash of the effective configuration (base files merged)
};

struct AblationSuite {
  std::string path;
  std::vector<SuiteScenario> scenarios;
  std::optional<double> duration_s;  // overrides every scenario's
  std::vector<std::uint64_t> seeds;
  std::vector<SuiteConfig> configs;  // the file's default list; may be empty
  eval::TrajectoryRules rules;
};

// Loads and checks the suite and every scenario it names (before anything is rendered); throws mvp::Error
// naming the file and the key. `scenario_dir` holds the built-in scenarios.
AblationSuite loadAblationSuite(const std::string& path, const std::string& scenario_dir);

// Pipeline files, relative to `base_dir` (empty: the working directory), loaded (not yet checked: the run
// does that) for their fingerprints. Throws mvp::Error naming `source` and `location` (the suite file and
// its key, or the command-line option) when one does not exist or two share a file stem.
std::vector<SuiteConfig> resolveConfigs(const std::vector<std::string>& paths, const std::string& base_dir,
                                        const std::string& source, const std::string& location);

// Every scenario x seed x configuration of the suite, with the fingerprints of the scenario and what the
// simulator makes of it at that seed (dataset: sim::simulatedSiteDigest, seconds per scenario and seed)
// and of the configuration and scoring rules (run) in the jobs.
std::vector<eval::BatchJob> suiteJobs(const AblationSuite& suite);

}  // namespace mvp::tools
