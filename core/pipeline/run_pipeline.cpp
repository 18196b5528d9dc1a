#include "core/pipeline/run_pipeline.hpp"

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <spdlog/spdlog.h>

#include "core/config/config.hpp"
#include "core/io/json_file.hpp"
#include "core/io/tum.hpp"
#include "core/pipeline/pipeline_graph.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

// The keys of run.json that modules may report and that the contract puts at top level.
constexpr const char* kLiftedKeys[] = {"keyframes", "maps", "initializer", "time_to_metric_scale_s", "clip_s"};

// A dataset file in DIR/mav0 (EuRoC layout) or DIR, as AslDataset looks for it; empty when absent.
fs::path datasetFile(const std::string& dataset_dir, const std::string& relative) {
  for (const fs::path& root : {fs::path(dataset_dir) / "mav0", fs::path(dataset_dir)}) {
    if (fs::exists(root / relative)) return root / relative;
  }
  return {};
}

std::optional<StampedPose> readInitPose(const std::string& dataset_dir) {
  const fs::path path = datasetFile(dataset_dir, "init_pose.tum");
  if (path.empty()) return std::nullopt;
  const std::vector<StampedPose> poses = readTum(path.string());
  if (poses.empty()) throw Error(path.string(), "", "init_pose.tum holds no pose");
  return poses.front();
}

}  // namespace

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is KiB on Linux
}

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

Rig resolveRig(const std::string& dataset_dir, const std::string& calibration, const std::string& imu,
               const std::string& masks) {
  if (!calibration.empty()) {
    const std::string imu_path =
        imu.empty() ? (fs::path(calibration).parent_path() / "kalibr_imu_chain.yaml").string() : imu;
    return loadKalibrRig(calibration, imu_path, masks);
  }
  const fs::path calib = datasetFile(dataset_dir, "calib");
  if (!calib.empty() && fs::exists(calib / "kalibr_imucam_chain.yaml")) {
    return loadKalibrRig((calib / "kalibr_imucam_chain.yaml").string(), (calib / "kalibr_imu_chain.yaml").string(),
                         masks);
  }
  const fs::path euroc_camera = datasetFile(dataset_dir, "cam0/sensor.yaml");
  if (!euroc_camera.empty()) return loadEurocRig(euroc_camera.parent_path().parent_path().string());
  throw Error(dataset_dir, "", "no rig: the dataset has no calib/kalibr_imucam_chain.yaml nor EuRoC sensor.yaml files, "
                               "and the configuration names no rig.calibration");
}

nlohmann::json runPipeline(const RunOptions& options) {
  // 1. Configuration, fully checked before any data is touched.
  Config config = Config::load(options.config_path);
  for (const std::string& assignment : options.overrides) config.applyOverride(assignment);
  const ConfigNode root = config.root();
  root.get<std::string>("description", "");
  const ConfigNode pipeline = root.child("pipeline", true);
  const int threads = pipeline.getInRange<int>("threads", 0, 0, 64);
  const ConfigNode rig_config = root.child("rig", true);
  const std::string calibration = rig_config.get<std::string>("calibration", "");
  const std::string imu_file = rig_config.get<std::string>("imu", "");
  const std::string mask_dir = rig_config.get<std::string>("masks", "");
  const bool rotate_180 = rig_config.get<bool>("rotate_180", false);
  PipelineGraph graph(root);
  config.rejectUnusedKeys();

  // 2. Inputs: the dataset folder, or the one the source generates.
  std::error_code ec;
  fs::create_directories(options.output_dir, ec);
  if (!fs::is_directory(options.output_dir)) throw Error(options.output_dir, "", "cannot create the run folder");
  std::string dataset_dir = options.dataset_dir;
  if (const std::optional<std::string> generated = graph.source().generateDataset(options.output_dir)) {
    if (!dataset_dir.empty()) {
      throw Error(options.config_path, "", "source '" + graph.source().name() + "' generates its data: run without a dataset");
    }
    dataset_dir = *generated;
  } else if (dataset_dir.empty()) {
    throw Error(options.config_path, "", "source '" + graph.source().name() + "' reads a dataset: a dataset folder is needed");
  }
  if (!fs::is_directory(dataset_dir)) throw Error(dataset_dir, "", "dataset folder not found");
  Rig rig = resolveRig(dataset_dir, calibration, imu_file, mask_dir);
  if (rotate_180) {
    for (RigCamera& camera : rig.cameras) rotateCamera180(&camera);
  }
  RunContext context;
  context.dataset_dir = dataset_dir;
  context.output_dir = options.output_dir;
  context.rig = &rig;
  context.init_pose = readInitPose(dataset_dir);
  context.deterministic = threads == 0;
  config.write((fs::path(options.output_dir) / "config.yaml").string());

  // 3. Run.
  spdlog::info("running {} modules ({}) on {}", graph.moduleNames().size(),
               threads == 0 ? "deterministic, single thread" : std::to_string(threads) + " threads", dataset_dir);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start_s = processCpuSeconds();
  graph.start(context);
  graph.run(threads, options.show_progress);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // 4. Report.
  const double duration_s = graph.source().sequenceDuration();
  nlohmann::json report;
  report["sequence_duration_s"] = duration_s;
  report["wall_time_s"] = wall_s;
  report["cpu_time_s"] = processCpuSeconds() - cpu_start_s;  // all threads, user + system
  report["realtime_factor"] = duration_s > 0.0 ? wall_s / duration_s : 0.0;
  report["peak_rss_mb"] = peakRssMb();
  report["frames"] = graph.source().framesProduced();
  report["keyframes"] = 0;
  report["maps"] = 0;
  report["time_to_metric_scale_s"] = nullptr;
  report["initializer"] = "none";
  const nlohmann::json modules = graph.moduleReports();
  for (const auto& [module_name, module_report] : modules.items()) {
    for (const char* key : kLiftedKeys) {
      if (module_report.contains(key)) report[key] = module_report[key];
    }
  }
  report["modules"] = modules;
  report["threads"] = threads;
  report["config"] = options.config_path;
  report["dataset"] = dataset_dir;
  writeJsonFile((fs::path(options.output_dir) / "run.json").string(), report);
  spdlog::info("{} frames, {:.2f} s of data in {:.2f} s (real-time factor {:.3f})",
               report["frames"].get<std::size_t>(), duration_s, wall_s, report["realtime_factor"].get<double>());
  return report;
}

}  // namespace mvp
