#include "sim/measurement_simulation.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "core/io/json_file.hpp"
#include "sim/dataset_writer.hpp"
#include "sim/embree_scene.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

const char* surfaceName(Surface surface) {
  switch (surface) {
    case Surface::Wall: return "wall";
    case Surface::Floor: return "floor";
    case Surface::Ceiling: return "ceiling";
    case Surface::Column: return "column";
    case Surface::Clutter: return "clutter";
    case Surface::Prop: return "prop";
    case Surface::Scaffold: return "scaffold";
    case Surface::Pipe: return "pipe";
    case Surface::Lamp: return "lamp";
  }
  return "unknown";
}

// Uniform by area over every triangle but the lamps (bright, featureless boxes).
std::vector<Landmark> sampleLandmarks(const SiteModel& model, double per_m2, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Landmark> landmarks;
  for (std::size_t i = 0; i < model.triangles.size(); ++i) {
    if (model.tags[i].surface == Surface::Lamp) continue;
    const Eigen::Vector3d a = model.vertices[model.triangles[i][0]].cast<double>();
    const Eigen::Vector3d b = model.vertices[model.triangles[i][1]].cast<double>();
    const Eigen::Vector3d c = model.vertices[model.triangles[i][2]].cast<double>();
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const auto count = static_cast<int>(std::floor(area * per_m2 + uniform(rng)));
    for (int k = 0; k < count; ++k) {
      double u = uniform(rng);
      double v = uniform(rng);
      if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
      }
      landmarks.push_back({a + u * (b - a) + v * (c - a), model.tags[i].surface});
    }
  }
  return landmarks;
}

bool insideMask(const RigCamera& camera, const Eigen::Vector2d& uv) {
  const long u = std::lround(uv.x());
  const long v = std::lround(uv.y());
  if (u < 0 || v < 0 || u >= camera.model->width() || v >= camera.model->height()) return false;
  return camera.valid_mask.empty() || camera.valid_mask.at<unsigned char>(static_cast<int>(v), static_cast<int>(u)) != 0;
}

}  // namespace

SimulatedMeasurements observeSite(const SiteModel& model, const std::vector<RigCamera>& cameras,
                                  const std::vector<double>& frame_times,
                                  const std::function<SE3(std::size_t camera, double t)>& pose,
                                  const MeasurementOptions& options) {
  std::mt19937_64 rng(options.seed ^ 0x6c616e646d61726bULL);
  std::normal_distribution<double> normal(0.0, 1.0);
  const EmbreeScene scene(model);
  SimulatedMeasurements out;
  out.landmarks = sampleLandmarks(model, options.landmarks_per_m2, rng);
  for (const double t : frame_times) {
    MeasurementFrame frame;
    frame.t = t;
    frame.cameras.resize(cameras.size());
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      const SE3 T_world_cam = pose(c, t);
      const SE3 T_cam_world = T_world_cam.inverse();
      for (std::size_t l = 0; l < out.landmarks.size(); ++l) {
        const Eigen::Vector3d& p_world = out.landmarks[l].p_world;
        const Eigen::Vector3d p_cam = T_cam_world * p_world;
        if (p_cam.norm() > options.max_depth_m || !cameras[c].model->inFieldOfView(p_cam)) continue;
        Eigen::Vector2d uv;
        if (!cameras[c].model->project(p_cam, &uv) || !insideMask(cameras[c], uv)) continue;
        if (scene.occluded(T_world_cam.translation(), p_world)) continue;
        const Eigen::Vector2d noise(normal(rng), normal(rng));
        frame.cameras[c].push_back({l, uv + options.pixel_sigma * noise});
      }
    }
    out.frames.push_back(std::move(frame));
  }
  return out;
}

SimulatedMeasurements simulateMeasurements(const SimulatedSite& site, const MeasurementOptions& options) {
  SimulatedMeasurements out = observeSite(site.model, site.rig.rig.cameras, site.frame_times,
                                          [&site](std::size_t c, double t) { return site.cameraPose(c, t); }, options);
  out.imu = site.imu.samples;
  out.ground_truth = site.groundTruth();
  return out;
}

void writeMeasurements(const SimulatedMeasurements& measurements, const std::string& dir) {
  fs::create_directories(dir);
  char line[256];
  std::string landmarks = "id,x,y,z,surface\n";
  for (std::size_t i = 0; i < measurements.landmarks.size(); ++i) {
    const Landmark& l = measurements.landmarks[i];
    std::snprintf(line, sizeof line, "%zu,%.17g,%.17g,%.17g,%s\n", i, l.p_world.x(), l.p_world.y(), l.p_world.z(),
                  surfaceName(l.surface));
    landmarks += line;
  }
  writeTextFileAtomically((fs::path(dir) / "landmarks.csv").string(), landmarks);
  std::string observations = "#timestamp [ns],camera,landmark,u,v\n";
  for (const MeasurementFrame& frame : measurements.frames) {
    const long long t_ns = toNanoseconds(frame.t);
    for (std::size_t c = 0; c < frame.cameras.size(); ++c) {
      for (const Observation& o : frame.cameras[c]) {
        std::snprintf(line, sizeof line, "%lld,%zu,%zu,%.17g,%.17g\n", t_ns, c, o.landmark, o.pixel.x(), o.pixel.y());
        observations += line;
      }
    }
  }
  writeTextFileAtomically((fs::path(dir) / "observations.csv").string(), observations);
}

}  // namespace mvp::sim
