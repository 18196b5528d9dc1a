#include "tools/ablation_suite.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "core/config/config.hpp"
#include "core/error.hpp"
#include "core/stable_hash.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace fs = std::filesystem;

namespace mvp::tools {
namespace {

// "NAME" is a built-in scenario; anything with a folder or a .yaml ending is a file beside the suite.
std::string resolveScenarioEntry(const ConfigNode& root, const std::string& entry, std::size_t index,
                                 const fs::path& suite_dir, const std::string& scenario_dir) {
  const std::string key = "key scenarios[" + std::to_string(index) + "]";
  std::error_code ec;
  const bool is_file = fs::path(entry).has_parent_path() || fs::path(entry).extension() == ".yaml";
  if (is_file) {
    const fs::path path = fs::path(entry).is_absolute() ? fs::path(entry) : suite_dir / entry;
    if (!fs::is_regular_file(path, ec)) {
      throw Error(root.source(), key, "scenario file " + path.lexically_normal().string() + " does not exist");
    }
    return path.lexically_normal().string();
  }
  const fs::path builtin = fs::path(scenario_dir) / (entry + ".yaml");
  if (!fs::is_regular_file(builtin, ec)) {
    throw Error(root.source(), key, "no built-in scenario '" + entry + "' in " + scenario_dir);
  }
  return builtin.string();
}

std::vector<std::uint64_t> readSeeds(const ConfigNode& root) {
  const std::vector<long long> values = root.get<std::vector<long long>>("seeds");
  if (values.empty()) root.fail("seeds", "the list is empty: give at least one seed");
  std::vector<std::uint64_t> seeds;
  for (const long long value : values) {
    if (value < 0) root.fail("seeds", "seed " + std::to_string(value) + " is negative");
    seeds.push_back(static_cast<std::uint64_t>(value));
  }
  return seeds;
}

eval::TrajectoryRules readRules(const ConfigNode& node) {
  eval::TrajectoryRules rules;
  rules.skip_s = node.getInRange("skipped_head_s", rules.skip_s, 0.0, 1e4);
  rules.match_tolerance_s = node.getInRange("match_tolerance_s", rules.match_tolerance_s, 1e-4, 1.0);
  return rules;
}

}  // namespace

AblationSuite loadAblationSuite(const std::string& path, const std::string& scenario_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path, "", "suite file does not exist");
  const Config config = Config::load(path);
  const ConfigNode root = config.root();
  const fs::path suite_dir = fs::absolute(path).parent_path();
  AblationSuite suite;
  suite.path = path;
  root.get<std::string>("description", "");
  if (root.has("duration_s")) suite.duration_s = root.getInRange<double>("duration_s", 0.5, 1e5);
  suite.seeds = readSeeds(root);
  suite.rules = readRules(root.child("eval", true));
  const std::vector<std::string> entries = root.get<std::vector<std::string>>("scenarios");
  if (entries.empty()) root.fail("scenarios", "the list is empty: give at least one scenario");
  const std::string overrides = suite.duration_s ? "duration_s: " + std::to_string(*suite.duration_s) : "";
  std::set<std::string> labels;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    SuiteScenario scenario;
    scenario.path = resolveScenarioEntry(root, entries[i], i, suite_dir, scenario_dir);
    scenario.label = eval::safeLabel(scenario.path);
    if (!labels.insert(scenario.label).second) {
      throw Error(path, "key scenarios[" + std::to_string(i) + "]",
                  "two scenarios are named '" + scenario.label + "'; their runs would share a folder");
    }
    sim::loadScenario(scenario.path);  // a broken scenario stops the batch before anything is rendered
    scenario.fingerprint = stableHash(Config::load(scenario.path).dump() + "\n" + overrides);
    suite.scenarios.push_back(scenario);
  }
  if (root.has("configs")) {
    const std::vector<std::string> configs = root.get<std::vector<std::string>>("configs");
    suite.configs = resolveConfigs(configs, suite_dir.string(), path, "key configs");
  }
  config.rejectUnusedKeys();
  return suite;
}

std::vector<SuiteConfig> resolveConfigs(const std::vector<std::string>& paths, const std::string& base_dir,
                                        const std::string& source, const std::string& location) {
  std::vector<SuiteConfig> configs;
  std::set<std::string> labels;
  std::error_code ec;
  for (const std::string& given : paths) {
    const bool as_given = fs::path(given).is_absolute() || base_dir.empty();
    const fs::path path = as_given ? fs::path(given) : fs::path(base_dir) / given;
    if (!fs::is_regular_file(path, ec)) {
      throw Error(source, location, "pipeline file " + path.lexically_normal().string() + " does not exist");
    }
    SuiteConfig config{eval::safeLabel(given), path.lexically_normal().string(), ""};
    if (!labels.insert(config.label).second) {
      throw Error(source, location,
                  "two configurations are named '" + config.label + "'; their runs would share a folder");
    }
    config.fingerprint = stableHash(Config::load(config.path).dump());
    configs.push_back(config);
  }
  return configs;
}

std::vector<eval::BatchJob> suiteJobs(const AblationSuite& suite) {
  std::vector<std::string> scenarios;
  std::vector<std::string> configs;
  for (const SuiteScenario& scenario : suite.scenarios) scenarios.push_back(scenario.label);
  for (const SuiteConfig& config : suite.configs) configs.push_back(config.label);
  const std::string rules = "skipped_head_s: " + std::to_string(suite.rules.skip_s) +
                            "\nmatch_tolerance_s: " + std::to_string(suite.rules.match_tolerance_s);
  std::vector<eval::BatchJob> jobs = eval::expandSuite(scenarios, configs, suite.seeds);
  // The dataset key also holds what the simulator makes of the scenario and seed, so a render cached by
  // an older simulator is not reused for the same YAML.
  std::map<std::pair<std::string, std::uint64_t>, std::string> site_digests;
  for (eval::BatchJob& job : jobs) {
    for (const SuiteScenario& scenario : suite.scenarios) {
      if (scenario.label != job.scenario) continue;
      std::string& digest = site_digests[{scenario.label, job.seed}];
      if (digest.empty()) {
        sim::SimulateOptions options;
        options.scenario = scenario.path;
        options.seed = job.seed;
        options.duration_s = suite.duration_s;
        digest = sim::simulatedSiteDigest(options);
      }
      job.fingerprint = stableHash(scenario.fingerprint + "\n" + digest);
    }
    for (const SuiteConfig& config : suite.configs) {
      if (config.label == job.config) job.run_fingerprint = stableHash(config.fingerprint + "\n" + rules);
    }
  }
  return jobs;
}

}  // namespace mvp::tools
