#pragma once
// The batch's tables: every metric of every run, and the mean of each metric per configuration (over
// scenarios and seeds, successful runs only), as markdown and as JSON.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/batch/batch_runner.hpp"

namespace mvp::eval {

struct BatchMetric {
  std::string label;    // column header
  std::string pointer;  // JSON pointer into report.json, "/wall_detection/f1"
};

// coverage, the two APEs and scores, RPE, wall detection and matching F1.
const std::vector<BatchMetric>& batchMetrics();

// {"runs": [{"scenario", "config", "seed", "error", <metric>: value|null}], "means": [{"config", "runs", <metric>}]}
nlohmann::json batchTablesJson(const std::vector<BatchResult>& results);
std::string batchTablesMarkdown(const nlohmann::json& tables);

// tables.json and tables.md in `out_dir`.
void writeBatchTables(const std::vector<BatchResult>& results, const std::string& out_dir);

}  // namespace mvp::eval
