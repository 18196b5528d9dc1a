#pragma once
// `mvp_slam simulate`: builds the scenario's site and writes the whole dataset folder (images, labels,
// IMU, calibration, plan files, ground truth, initial pose, walls_gt.json, scenario.json).
#include <cstdint>
#include <optional>
#include <string>

#include "sim/simulated_site.hpp"

namespace mvp::sim {

struct SimulateOptions {
  std::string scenario;                  // a YAML path or a built-in name
  std::string scenario_dir;              // where built-in names are looked up (configs/scenarios)
  std::string out_dir;
  std::optional<std::uint64_t> seed;     // overrides the scenario's
  std::optional<double> duration_s;      // overrides the scenario's
  int threads = 0;                       // rendering threads; 0 = all cores
  bool render = true;                    // false: everything but the images (fast, for tests)
  bool measurements = false;             // also landmarks.csv and observations.csv (measurement_simulation)
};

struct SimulateSummary {
  std::size_t frames = 0;
  std::size_t imu_samples = 0;
  std::size_t doors = 0;
  double duration_s = 0;
  double render_seconds = 0;
  double total_seconds = 0;
  std::string digest;  // simulatedSiteDigest of the options; empty when no images were rendered
};

SimulateSummary simulateToDataset(const SimulateOptions& options);

// A hash of what the simulator makes of the options' scenario: the camera motion, the IMU samples, the 3D
// site, the door cuts and the pixels and labels of a dozen frames spread over the sequence. It changes when
// the simulator's code does (a cached render of the same YAML is then stale), not only when the scenario
// does. Costs seconds (a dozen frame pairs rendered). simulateToDataset writes it into scenario.json.
std::string simulatedSiteDigest(const SimulateOptions& options);

// The dataset files of a site that are not sensor streams: calib/ (Kalibr files of the scaled rig and the
// masks), the plan files, groundtruth.tum and init_pose.tum.
void writeSiteFiles(const SimulatedSite& site, const std::string& out_dir);

}  // namespace mvp::sim
