#include "eval/batch/batch_tables.hpp"

#include <cstdio>
#include <filesystem>
#include <map>

#include "core/io/json_file.hpp"

namespace mvp::eval {
namespace {

using nlohmann::json;

std::string cell(const json& value) {
  if (!value.is_number()) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", value.get<double>());
  return text;
}

}  // namespace

const std::vector<BatchMetric>& batchMetrics() {
  static const std::vector<BatchMetric> metrics{
      {"coverage", "/coverage"},
      {"APE 2D [m]", "/ape_2d_rmse_m"},
      {"score loc.", "/score_localization"},
      {"APE 3D [m]", "/ape_3d_rmse_m"},
      {"score SLAM", "/score_slam"},
      {"RPE/10m [m]", "/rpe_10m_trans_rmse_m"},
      {"wall det. F1", "/wall_detection/f1"},
      {"wall match F1", "/wall_matching/f1"},
      {"metric scale [s]", "/slam/time_to_metric_scale_s"},
      {"IMU scale [s]", "/slam/time_to_imu_observed_scale_s"},
      {"map resets", "/slam/map_resets"},
      {"maps merged", "/slam/maps_merged"},
      {"merged by place", "/slam/maps_merged_by_place"},
  };
  return metrics;
}

json batchTablesJson(const std::vector<BatchResult>& results) {
  json runs = json::array();
  std::vector<std::string> config_order;
  std::map<std::string, std::map<std::string, std::pair<double, std::size_t>>> sums;  // config -> metric -> sum, n
  std::map<std::string, std::size_t> run_counts;
  for (const BatchResult& result : results) {
    json row{{"scenario", result.job.scenario}, {"config", result.job.config}, {"seed", result.job.seed},
             {"error", result.error}};
    if (!sums.count(result.job.config)) config_order.push_back(result.job.config);
    auto& config_sums = sums[result.job.config];
    if (result.error.empty()) ++run_counts[result.job.config];
    for (const BatchMetric& metric : batchMetrics()) {
      const json::json_pointer pointer(metric.pointer);
      const bool present = result.report.is_object() && result.report.contains(pointer) &&
                           result.report.at(pointer).is_number();
      row[metric.label] = present ? result.report.at(pointer) : json(nullptr);
      if (present) {
        config_sums[metric.label].first += result.report.at(pointer).get<double>();
        ++config_sums[metric.label].second;
      }
    }
    runs.push_back(row);
  }
  json means = json::array();
  for (const std::string& config : config_order) {
    json row{{"config", config}, {"runs", run_counts[config]}};
    for (const BatchMetric& metric : batchMetrics()) {
      const auto it = sums[config].find(metric.label);
      row[metric.label] = it == sums[config].end() || it->second.second == 0
                              ? json(nullptr)
                              : json(it->second.first / static_cast<double>(it->second.second));
    }
    means.push_back(row);
  }
  return {{"runs", runs}, {"means", means}};
}

std::string batchTablesMarkdown(const json& tables) {
  std::string header = "|";
  std::string rule = "|";
  for (const BatchMetric& metric : batchMetrics()) {
    header += " " + metric.label + " |";
    rule += "---|";
  }
  std::string text = "## Runs\n\n| scenario | config | seed |" + header.substr(1) + " error |\n|---|---|---|" +
                     rule.substr(1) + "---|\n";
  for (const json& row : tables.at("runs")) {
    text += "| " + row.at("scenario").get<std::string>() + " | " + row.at("config").get<std::string>() + " | " +
            std::to_string(row.at("seed").get<std::uint64_t>()) + " |";
    for (const BatchMetric& metric : batchMetrics()) text += " " + cell(row.at(metric.label)) + " |";
    text += " " + row.at("error").get<std::string>() + " |\n";
  }
  text += "\n## Means per configuration\n\n| config | runs |" + header.substr(1) + "\n|---|---|" + rule.substr(1) + "\n";
  for (const json& row : tables.at("means")) {
    text += "| " + row.at("config").get<std::string>() + " | " + std::to_string(row.at("runs").get<std::size_t>()) + " |";
    for (const BatchMetric& metric : batchMetrics()) text += " " + cell(row.at(metric.label)) + " |";
    text += "\n";
  }
  return text;
}

void writeBatchTables(const std::vector<BatchResult>& results, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  const json tables = batchTablesJson(results);
  writeJsonFile((std::filesystem::path(out_dir) / "tables.json").string(), tables);
  writeTextFileAtomically((std::filesystem::path(out_dir) / "tables.md").string(), batchTablesMarkdown(tables));
}

}  // namespace mvp::eval
