#include "eval/batch/batch_runner.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "core/error.hpp"
#include "core/io/json_file.hpp"
#include "eval/batch/file_lock.hpp"
#include "eval/run_evaluation.hpp"

namespace fs = std::filesystem;

namespace mvp::eval {
namespace {

// One lock per dataset folder, so two jobs of one dataset render it once (the lock file alone is not
// enough: on some file systems flock does not exclude threads of one process).
class DatasetLocks {
 public:
  std::mutex& of(const std::string& key) {
    const std::lock_guard<std::mutex> guard(mutex_);
    std::unique_ptr<std::mutex>& lock = locks_[key];
    if (!lock) lock = std::make_unique<std::mutex>();
    return *lock;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<std::mutex>> locks_;
};

// Renders into a temporary folder and renames it into place when done: an interrupted render leaves only
// the temporary, which the next attempt clears. Another process sharing the cache waits on the dataset's
// lock file instead of rendering into the same temporary. Returns whether it rendered.
bool ensureDataset(const BatchJob& job, const std::string& dataset_dir, const RenderDataset& render) {
  const fs::path locks = fs::path(dataset_dir).parent_path() / kDatasetLockFolder;
  fs::create_directories(locks);
  const ExclusiveFileLock lock((locks / fs::path(dataset_dir).filename()).string());
  if (fs::exists(fs::path(dataset_dir) / kDatasetCompleteMarker)) return false;
  const fs::path partial = dataset_dir + ".partial";
  fs::remove_all(partial);
  fs::remove_all(dataset_dir);  // a folder without the marker is an unfinished render
  fs::create_directories(partial);
  render(job.scenario, job.seed, partial.string());
  std::ofstream(partial / kDatasetCompleteMarker) << job.scenario << " seed " << job.seed << "\n";
  fs::rename(partial, dataset_dir);
  return true;
}

// The SLAM's robustness figures from the run's run.json (the paper's initialization and robustness
// table): null where the run has no SLAM module.
nlohmann::json slamFigures(const fs::path& run_json) {
  nlohmann::json figures = nlohmann::json::object();
  if (!fs::exists(run_json)) return figures;
  const nlohmann::json run = readJsonFile(run_json.string());
  const nlohmann::json::json_pointer slam("/modules/slam");
  if (!run.contains(slam)) return figures;
  for (const char* key : {"time_to_metric_scale_s", "time_to_imu_observed_scale_s", "initializer", "map_resets",
                          "maps_merged", "inertial_initialized"}) {
    figures[key] = run.at(slam).value(key, nlohmann::json(nullptr));
  }
  const nlohmann::json::json_pointer by_place("/modules/slam/loop_closing/maps_merged");
  figures["maps_merged_by_place"] = run.contains(by_place) ? run.at(by_place) : nlohmann::json(nullptr);
  return figures;
}

void runJob(BatchResult& result, const RenderDataset& render, const RunConfig& run, const EvaluationRequest& evaluation,
            DatasetLocks& locks) {
  const fs::path report_path = fs::path(result.run_dir) / "report.json";
  if (fs::exists(report_path)) {
    nlohmann::json report = readJsonFile(report_path.string());
    // A report made from another dataset, or with another configuration or rules, is redone.
    const nlohmann::json recorded = report.value("job", nlohmann::json::object());
    if (recorded.value("dataset", std::string()) == datasetKey(result.job) &&
        recorded.value("run_fingerprint", std::string()) == result.job.run_fingerprint) {
      // Derived from run.json, so read again: a newer tool may report more of it.
      report["slam"] = slamFigures(fs::path(result.run_dir) / "run.json");
      result.report = std::move(report);
      result.reused = true;
      return;
    }
  }
  {
    const std::lock_guard<std::mutex> guard(locks.of(result.dataset_dir));
    result.rendered = ensureDataset(result.job, result.dataset_dir, render);
  }
  fs::remove_all(result.run_dir);  // leftovers of an interrupted run
  fs::create_directories(result.run_dir);
  run(result.job.config, result.dataset_dir, result.run_dir);
  EvaluationRequest request = evaluation;
  request.dataset_dir = result.dataset_dir;
  request.run_dir = result.run_dir;
  nlohmann::json report = reportJson(evaluateRun(request));
  report["slam"] = slamFigures(fs::path(result.run_dir) / "run.json");
  report["job"] = {{"scenario", result.job.scenario}, {"config", result.job.config}, {"seed", result.job.seed},
                   {"dataset", datasetKey(result.job)}, {"run_fingerprint", result.job.run_fingerprint}};
  writeJsonFile(report_path.string(), report);  // last: its presence means the job is finished
  result.report = std::move(report);
}

}  // namespace

std::vector<BatchResult> runBatch(const std::vector<BatchJob>& jobs, const RenderDataset& render,
                                  const RunConfig& run, const BatchOptions& options) {
  if (options.out_dir.empty()) throw Error("batch", "", "no output folder");
  if (options.cache_dir.empty()) throw Error("batch", "", "no dataset cache folder");
  std::vector<BatchResult> results(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    results[i].job = jobs[i];
    results[i].dataset_dir = (fs::path(options.cache_dir) / datasetKey(jobs[i])).string();
    results[i].run_dir = (fs::path(options.out_dir) / "runs" / runKey(jobs[i])).string();
  }
  DatasetLocks locks;
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < results.size(); i = next++) {
      try {
        runJob(results[i], render, run, options.evaluation, locks);
      } catch (const std::exception& e) {  // mvp::Error, or a filesystem error of the cache
        results[i].error = e.what();
        results[i].report = nullptr;
      }
    }
  };
  const std::size_t count = std::max<std::size_t>(1, std::min(options.workers, jobs.size()));
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < count; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& thread : threads) thread.join();
  return results;
}

}  // namespace mvp::eval
