#include "eval/batch/batch_job.hpp"

#include <cctype>
#include <filesystem>

namespace mvp::eval {

std::vector<BatchJob> expandSuite(const std::vector<std::string>& scenarios, const std::vector<std::string>& configs,
                                  const std::vector<std::uint64_t>& seeds) {
  std::vector<BatchJob> jobs;
  for (const std::string& scenario : scenarios) {
    for (std::uint64_t seed : seeds) {
      for (const std::string& config : configs) jobs.push_back({scenario, config, seed, {}, {}});
    }
  }
  return jobs;
}

std::string safeLabel(const std::string& name_or_path) {
  std::string label = std::filesystem::path(name_or_path).stem().string();
  for (char& c : label) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    if (!safe) c = '_';
  }
  return label.empty() ? "_" : label;
}

std::string datasetKey(const BatchJob& job) {
  const std::string hash = job.fingerprint.empty() ? "" : "-" + job.fingerprint;
  return safeLabel(job.scenario) + hash + "-seed" + std::to_string(job.seed);
}

std::string runKey(const BatchJob& job) {
  return safeLabel(job.scenario) + "/" + safeLabel(job.config) + "/seed" + std::to_string(job.seed);
}

}  // namespace mvp::eval
