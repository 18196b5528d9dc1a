#include "sim/simulation.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <sstream>

#include <unistd.h>

#include "core/io/json_file.hpp"
#include "core/stable_hash.hpp"
#include "core/io/tum.hpp"
#include "sim/dataset_writer.hpp"
#include "sim/measurement_simulation.hpp"
#include "sim/scenario.hpp"
#include "sim/simulated_site.hpp"
#include "sim/site_frames.hpp"
#include "sim/site_renderer.hpp"
#include "sim/walls_ground_truth.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A wall run counts as seen in a frame when it covers this many pixels at the default half resolution.
constexpr double kVisiblePixelsAtHalfScale = 400.0;

void copyPlanFiles(const SimulatedSite& site, const std::string& out_dir) {
  const fs::path plan(site.plan_path);
  const fs::path out(out_dir);
  std::error_code ec;
  const auto copyIfOther = [&](const fs::path& from, const std::string& name) {
    if (!fs::exists(from, ec)) return;
    if (fs::exists(out / name, ec) && fs::equivalent(from, out / name, ec)) return;
    fs::copy_file(from, out / name, fs::copy_options::overwrite_existing);
  };
  const std::string ext = plan.extension().string();
  copyIfOther(plan, "floorplan" + ext);
  fs::path sidecar = plan;
  sidecar.replace_extension(".yaml");
  copyIfOther(sidecar, "floorplan.yaml");
}

nlohmann::json scenarioReport(const SimulatedSite& site, const SimulateSummary& summary) {
  const Scenario& s = site.scenario;
  return {{"scenario", s.name},
          {"source", s.source},
          {"seed", s.seed},
          {"plan", site.plan_path},
          {"trajectory", s.trajectory.tum_path.empty() ? "tour" : s.trajectory.tum_path},
          {"frames", summary.frames},
          {"duration_s", summary.duration_s},
          {"imu_samples", summary.imu_samples},
          {"resolution", {site.rig.rig.camera(0).model->width(), site.rig.rig.camera(0).model->height()}},
          {"doors_cut", site.doors.size()},
          {"as_built", {{"removed_faces", site.removed_faces}, {"offset_faces", site.offset_faces},
                        {"clutter", site.furnishing.clutter}, {"prop_clusters", site.furnishing.props},
                        {"scaffolds", site.furnishing.scaffolds}, {"pipes", site.furnishing.pipes},
                        {"lamps", site.furnishing.lamps}}},
          {"triangles", site.model.triangles.size()},
          {"render_seconds", summary.render_seconds}};
}

}  // namespace

void writeSiteFiles(const SimulatedSite& site, const std::string& out_dir) {
  writeKalibrCalibration(site.rig.rig, (fs::path(out_dir) / "calib").string());
  copyPlanFiles(site, out_dir);
  writeTum((fs::path(out_dir) / "groundtruth.tum").string(), site.groundTruth());
  writeTum((fs::path(out_dir) / "init_pose.tum").string(), {site.init_pose});
}

namespace {

// The options' scenario with their seed and duration overrides.
Scenario scenarioOf(const SimulateOptions& options) {
  Scenario scenario = loadScenario(resolveScenarioPath(options.scenario, options.scenario_dir));
  if (options.seed) scenario.seed = *options.seed;
  if (options.duration_s) scenario.duration_s = *options.duration_s;
  return scenario;
}

}  // namespace

std::string simulatedSiteDigest(const SimulateOptions& options) {
  const Scenario scenario = scenarioOf(options);
  // A generated plan is written while the site is built: into a scratch folder, not the dataset's.
  const fs::path scratch = fs::temp_directory_path() / ("mvp_site_digest_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const SimulatedSite site = buildSimulatedSite(scenario, scratch.string());
  fs::remove_all(scratch);
  std::ostringstream text;
  text.precision(9);
  for (const StampedPose& pose : site.groundTruth()) {
    text << pose.t << ' ' << pose.pose.translation().transpose() << ' ' << pose.pose.quaternion().coeffs().transpose()
         << '\n';
  }
  for (const Eigen::Vector3f& v : site.model.vertices) text << v.transpose() << '\n';
  for (std::size_t i = 0; i < site.model.triangles.size(); ++i) {
    const TriangleTag& tag = site.model.tags[i];
    text << site.model.triangles[i].transpose() << ' ' << static_cast<int>(tag.surface) << ' ' << tag.material << '\n';
  }
  for (const DoorCut& door : site.doors) text << door.centre.transpose() << ' ' << door.axis.transpose() << '\n';
  for (const ImuSample& s : site.imu.samples) text << s.t << ' ' << s.gyro.transpose() << ' ' << s.accel.transpose() << '\n';
  return stableHash(text.str());
}

SimulateSummary simulateToDataset(const SimulateOptions& options) {
  const auto start = Clock::now();
  const Scenario scenario = scenarioOf(options);
  fs::create_directories(options.out_dir);

  const SimulatedSite site = buildSimulatedSite(scenario, options.out_dir);
  const std::size_t cameras = site.rig.rig.cameras.size();
  DatasetWriter writer(options.out_dir, cameras);
  writer.writeImu(site.imu.samples);
  writeSiteFiles(site, options.out_dir);

  SimulateSummary summary;
  summary.frames = site.frame_times.size();
  summary.imu_samples = site.imu.samples.size();
  summary.doors = site.doors.size();
  summary.duration_s = site.frame_times.back() - site.frame_times.front();
  spdlog::info("simulate: {} ({} frames, {:.1f} s, {} doors cut, {} triangles)", scenario.name, summary.frames,
               summary.duration_s, summary.doors, site.model.triangles.size());

  std::vector<std::int64_t> stamps;
  for (const double t : site.frame_times) stamps.push_back(toNanoseconds(t));
  WallVisibility visibility;
  visibility.frames_seen.assign(site.model.wall_runs.size(), 0);
  if (options.render) {
    const auto render_start = Clock::now();
    RenderOptions render_options;
    render_options.threads = options.threads;
    const SiteRenderer renderer(site.model, site.rig.rig.cameras, scenario.appearance, scenario.seed, render_options);
    // One renderer per textureless interval: the same site with its surfaces' texture turned down.
    std::vector<std::unique_ptr<SiteRenderer>> plain_renderers;
    for (const TexturelessInterval& plain : scenario.faults.textureless) {
      AppearanceParams appearance = scenario.appearance;
      appearance.texture_contrast = plain.contrast;
      plain_renderers.push_back(
          std::make_unique<SiteRenderer>(site.model, site.rig.rig.cameras, appearance, scenario.seed, render_options));
    }
    const double scale = scenario.rig.resolution_scale;
    const int threshold = static_cast<int>(kVisiblePixelsAtHalfScale * scale * scale / 0.25);
    std::future<void> pending;
    for (std::size_t f = 0; f < site.frame_times.size(); ++f) {
      std::vector<RenderedView> views;
      std::vector<int> seen(site.model.wall_runs.size(), 0);
      double brightness = 1.0;
      const double since_start = site.frame_times[f] - site.frame_times.front();
      const bool dark = scenario.faults.isDark(since_start, &brightness);
      const TexturelessInterval* plain = scenario.faults.texturelessAt(since_start);
      const SiteRenderer& frame_renderer =
          plain ? *plain_renderers[static_cast<std::size_t>(plain - scenario.faults.textureless.data())] : renderer;
      for (std::size_t c = 0; c < cameras; ++c) {
        views.push_back(renderSiteFrame(site, frame_renderer, c, f));
        if (dark) views.back().image.convertTo(views.back().image, -1, brightness);
        for (std::size_t r = 0; r < seen.size(); ++r) seen[r] = dark ? seen[r] : std::max(seen[r], views.back().wall_run_pixels[r]);
      }
      for (std::size_t r = 0; r < seen.size(); ++r) visibility.frames_seen[r] += seen[r] >= threshold ? 1 : 0;
      // PNG encoding of frame f overlaps the rendering of frame f + 1.
      if (pending.valid()) pending.get();
      pending = std::async(std::launch::async, [&writer, views = std::move(views), stamp = stamps[f]] {
        for (std::size_t c = 0; c < views.size(); ++c) writer.writeFrame(c, stamp, views[c].image, views[c].labels);
      });
      if ((f + 1) % std::max<std::size_t>(1, site.frame_times.size() / 10) == 0) {
        spdlog::info("simulate: {}/{} frames", f + 1, site.frame_times.size());
      }
    }
    if (pending.valid()) pending.get();
    summary.render_seconds = secondsSince(render_start);
  }
  writer.finish(options.render ? stamps : std::vector<std::int64_t>{});
  if (options.measurements) {
    MeasurementOptions measurement_options;
    measurement_options.seed = scenario.seed;
    writeMeasurements(simulateMeasurements(site, measurement_options), options.out_dir);
  }
  writeJsonFile((fs::path(options.out_dir) / "walls_gt.json").string(),
                wallsGroundTruth(site.planned, site.as_built, site.model, visibility));
  summary.total_seconds = secondsSince(start);
  writeJsonFile((fs::path(options.out_dir) / "scenario.json").string(), scenarioReport(site, summary));
  spdlog::info("simulate: wrote {} in {:.1f} s ({:.1f} frame pairs/s rendering)", options.out_dir,
               summary.total_seconds, summary.render_seconds > 0 ? summary.frames / summary.render_seconds : 0.0);
  return summary;
}

}  // namespace mvp::sim
