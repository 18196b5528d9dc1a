#include "sim/simulation.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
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
          {"render_seconds", summary.render_seconds},
          {"digest", summary.digest}};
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

// The frames whose pixels the digest holds: spread evenly over the sequence, a few seconds of rendering.
constexpr std::size_t kDigestFrames = 12;

// The indices of those frames among `frames`, ascending.
std::vector<std::size_t> digestFrames(std::size_t frames) {
  std::vector<std::size_t> picked;
  for (std::size_t i = 0; i < kDigestFrames && frames > 0; ++i) {
    const std::size_t f = i * (frames - 1) / (kDigestFrames - 1);
    if (picked.empty() || picked.back() != f) picked.push_back(f);
  }
  return picked;
}

std::string bytesOf(const cv::Mat& image) {
  const cv::Mat dense = image.isContinuous() ? image : image.clone();
  return std::string(reinterpret_cast<const char*>(dense.data), dense.total() * dense.elemSize());
}

// What the simulator makes of a scenario before rendering: camera motion, 3D site, door cuts, IMU samples.
std::string siteText(const SimulatedSite& site) {
  std::ostringstream text;
  text.precision(17);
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
  return text.str();
}

// One rendered view's line in the digest: the hash of its image and label bytes.
std::string viewText(std::size_t frame, std::size_t camera, const RenderedView& view) {
  return std::to_string(frame) + ' ' + std::to_string(camera) + ' ' + stableHash(bytesOf(view.image)) + ' ' +
         stableHash(bytesOf(view.labels)) + '\n';
}

// The digest of a site and the lines of its digest frames' views.
std::string siteDigest(const SimulatedSite& site, const std::string& view_lines) {
  return stableHash(siteText(site) + view_lines);
}

}  // namespace

std::string simulatedSiteDigest(const SimulateOptions& options) {
  const Scenario scenario = scenarioOf(options);
  // A generated plan is written while the site is built: into a scratch folder, not the dataset's.
  const fs::path scratch = fs::temp_directory_path() / ("mvp_site_digest_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const SimulatedSite site = buildSimulatedSite(scenario, scratch.string());
  fs::remove_all(scratch);
  RenderOptions render_options;
  render_options.threads = options.threads;
  const SiteFrames frames(site, render_options);
  std::string views;
  for (const std::size_t f : digestFrames(site.frame_times.size())) {
    for (std::size_t c = 0; c < site.rig.rig.cameras.size(); ++c) views += viewText(f, c, frames.render(c, f));
  }
  return siteDigest(site, views);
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
    const SiteFrames frames(site, render_options);
    const std::vector<std::size_t> digest_frames = digestFrames(site.frame_times.size());
    std::string digest_views;
    const double scale = scenario.rig.resolution_scale;
    const int threshold = static_cast<int>(kVisiblePixelsAtHalfScale * scale * scale / 0.25);
    std::future<void> pending;
    for (std::size_t f = 0; f < site.frame_times.size(); ++f) {
      std::vector<RenderedView> views;
      std::vector<int> seen(site.model.wall_runs.size(), 0);
      const bool dark = frames.dark(f);
      for (std::size_t c = 0; c < cameras; ++c) {
        views.push_back(frames.render(c, f));
        if (std::binary_search(digest_frames.begin(), digest_frames.end(), f)) digest_views += viewText(f, c, views.back());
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
    summary.digest = siteDigest(site, digest_views);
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
