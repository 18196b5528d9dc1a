#pragma once
// `mvp_slam run` without the command line: load and check the configuration (before any data is opened),
// resolve the rig and the anchor pose, run the graph and write the run folder (config.yaml, run.json and
// whatever the sinks write).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/rig.hpp"

namespace mvp {

struct RunOptions {
  std::string config_path;
  std::string dataset_dir;  // empty when the pipeline's source generates its data (simulator)
  std::string output_dir;
  std::vector<std::string> overrides;  // "a.b.c=value"
  bool show_progress = true;
};

// Returns what it wrote to run.json. Throws mvp::Error on bad configuration or data.
nlohmann::json runPipeline(const RunOptions& options);

// The rig for a dataset: the config's `rig.calibration` (Kalibr) when given, else the dataset's calib/
// folder (Kalibr files under their Hilti names), else EuRoC sensor.yaml files.
Rig resolveRig(const std::string& dataset_dir, const std::string& calibration, const std::string& imu,
               const std::string& masks);

// Peak resident set size of this process, MiB.
double peakRssMb();
// User + system CPU time of the whole process so far (all threads).
double processCpuSeconds();

}  // namespace mvp
