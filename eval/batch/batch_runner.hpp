#pragma once
// Runs a list of batch jobs: renders each (scenario, seed) dataset once into a cache folder (normally
// outside the repository), runs each configuration on it, evaluates the run as `mvp_slam eval` does and
// keeps report.json beside it. Resumable: a dataset whose folder is complete and a run whose report.json
// exists (made from the same dataset key and run fingerprint) are reused, so a batch killed halfway redoes
// only the unfinished jobs, a changed scenario (new fingerprint, new key) is rendered and run again, and a
// changed configuration is run again on the cached dataset. Jobs run on several
// worker threads; a dataset needed by two jobs at once is rendered by one of them while the other waits.
//
// The renderer and the runner are callbacks, so the simulator (and, in tests, a fake) plugs in here.
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/batch/batch_job.hpp"
#include "eval/run_evaluation.hpp"

namespace mvp::eval {

// Writes the dataset of (scenario, seed) into `dataset_dir`, an empty folder that exists. Throws mvp::Error.
using RenderDataset = std::function<void(const std::string& scenario, std::uint64_t seed, const std::string& dataset_dir)>;
// Runs pipeline `config` on `dataset_dir`, writing the run folder `run_dir` (trajectory.tum, ...).
using RunConfig = std::function<void(const std::string& config, const std::string& dataset_dir, const std::string& run_dir)>;

struct BatchOptions {
  std::string out_dir;    // runs/<scenario>/<config>/seed<N>/ below it
  std::string cache_dir;  // rendered datasets, <scenario>-seed<N>/
  std::size_t workers = 2;
  // How each run is scored (estimate frame, rules); its dataset and run folders are filled in per job.
  EvaluationRequest evaluation;
};

struct BatchResult {
  BatchJob job;
  std::string dataset_dir;
  std::string run_dir;
  nlohmann::json report;  // report.json; null when the job failed
  bool reused = false;    // report.json was already there
  bool rendered = false;  // this job rendered its dataset (no complete one was cached)
  std::string error;      // the failure's one-line message; empty on success
};

// One result per job, in the jobs' order. A failing job is reported and leaves no report.json (so a
// later call retries it); the others go on.
std::vector<BatchResult> runBatch(const std::vector<BatchJob>& jobs, const RenderDataset& render,
                                  const RunConfig& run, const BatchOptions& options);

// The marker written last into a complete dataset folder.
inline constexpr const char* kDatasetCompleteMarker = ".complete";
// The folder of the cache that holds one lock file per dataset (renders of one dataset by two processes
// sharing the cache take turns).
inline constexpr const char* kDatasetLockFolder = ".locks";

}  // namespace mvp::eval
