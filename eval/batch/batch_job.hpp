#pragma once
// One cell of an ablation batch: a scenario rendered with a seed, run with a pipeline configuration.
#include <cstdint>
#include <string>
#include <vector>

namespace mvp::eval {

struct BatchJob {
  std::string scenario;  // a scenario name or file, as the renderer understands it
  std::string config;    // a pipeline YAML path
  std::uint64_t seed = 0;
  // Short hash (hex digits) of what the dataset is made from (scenario content, overrides), so that a
  // changed scenario gets a new cache folder instead of a stale dataset. Empty: the key has no hash.
  std::string fingerprint;
  // Short hash of what the run depends on besides the dataset (the configuration's content, the scoring
  // rules): a report made with another one is redone. Empty matches only an empty one.
  std::string run_fingerprint;
};

// Every scenario x config x seed, scenario-major (so a dataset's runs are next to each other).
std::vector<BatchJob> expandSuite(const std::vector<std::string>& scenarios, const std::vector<std::string>& configs,
                                  const std::vector<std::uint64_t>& seeds);

// File-name-safe labels: the stem of a path ("configs/ablations/no_plan.yaml" -> "no_plan"), with any
// character other than [A-Za-z0-9._-] replaced by '_'.
std::string safeLabel(const std::string& name_or_path);
// "<scenario>-<fingerprint>-seed<N>" ("<scenario>-seed<N>" without a fingerprint): the cached dataset's
// folder name (the configuration does not change the data).
std::string datasetKey(const BatchJob& job);
// "<scenario>/<config>/seed<N>": the run's folder below the batch's runs/ folder.
std::string runKey(const BatchJob& job);

}  // namespace mvp::eval
