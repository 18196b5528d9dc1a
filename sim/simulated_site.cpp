#include "sim/simulated_site.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "floorplan/floor_plan_loader.hpp"
#include "sim/as_built.hpp"
#include "sim/plan_extrusion.hpp"
#include "sim/site_generator.hpp"
#include "sim/tour_generator.hpp"
#include "sim/window_cuts.hpp"

namespace mvp::sim {
namespace {

constexpr double kTourClockStart_s = 10000.0;  // the Hilti bags' clock starts at +10000 s
constexpr double kDefaultTourDuration_s = 60.0;
constexpr double kImuMargin_s = 0.2;           // IMU data before the first and after the last frame

void loadPlan(const Scenario& s, const std::string& work_dir, SimulatedSite* site) {
  if (s.floorplan.generate) {
    const GeneratedSite generated = generateSite(*s.floorplan.generate);
    site->plan_path = writeGeneratedSite(generated, work_dir);
    site->windows = generated.windows;
  } else {
    site->plan_path = s.floorplan.path;
  }
  try {
    site->planned = loadFloorPlan(site->plan_path);
  } catch (const Error& e) {
    throw Error(s.source, "key floorplan", std::string("cannot load the plan: ") + e.what());
  }
  if (!site->planned.hasRaster()) throw Error(s.source, "key floorplan", "the plan has no wall raster");
}

void buildMotion(const Scenario& s, SimulatedSite* site) {
  const RigCamera& cam0 = site->rig.rig.camera(0);
  const double shift = cam0.time_shift_s;
  const TrajectoryFitOptions& fit = s.trajectory.fit;
  if (!s.trajectory.tum_path.empty()) {
    site->reference = readTum(s.trajectory.tum_path);
    if (site->reference.size() < 4) throw Error(s.trajectory.tum_path, "", "too few poses to replay");
    const double first = site->reference.front().t;
    const double last = site->reference.back().t;
    const double start = s.start_time.value_or(first);
    if (start < first || start >= last) {
      throw Error(s.source, "key start_time", "outside the trajectory's time range [" + std::to_string(first) + ", " +
                                                  std::to_string(last) + "]");
    }
    double end = s.duration_s ? start + *s.duration_s : last;
    if (end > last) {
      spdlog::warn("{}: duration_s clamped to the trajectory's end ({:.1f} s)", s.source, last - start);
      end = last;
    }
    site->trajectory = SmoothTrajectory::fitCam0Reference(site->reference, cam0.T_imu_cam, shift, fit);
    for (const StampedPose& p : site->reference) {
      if (p.t >= start && p.t <= end) site->frame_times.push_back(p.t);
    }
  } else {
    const double duration = s.duration_s.value_or(kDefaultTourDuration_s);
    const TourParams& tour = *s.trajectory.tour;
    const std::uint64_t seed = tour.seed ? tour.seed : s.seed;
    const std::vector<StampedPose> cam0_poses =
        generateTour(site->planned, tour, seed, kTourClockStart_s, duration, s.building.floor_z_m);
    site->trajectory = SmoothTrajectory::fitCam0Reference(cam0_poses, cam0.T_imu_cam, shift, fit);
    const double start = s.start_time.value_or(kTourClockStart_s);
    const double end = std::min(start + duration, cam0_poses.back().t - 0.5);
    for (double t = start; t <= end + 1e-9; t += 1.0 / s.rig.camera_rate_hz) {
      site->frame_times.push_back(std::round(t * 1e6) / 1e6);  // whole microseconds, as camera drivers stamp
    }
  }
  // Keep frames whose IMU time has IMU data on both sides.
  const double imu0 = std::max(site->trajectory.startTime(), site->frame_times.front() + shift - kImuMargin_s);
  const double imu1 = std::min(site->trajectory.endTime(), site->frame_times.back() + shift + kImuMargin_s);
  std::erase_if(site->frame_times, [&](double t) { return t + shift < imu0 + 0.002 || t + shift > imu1 - 0.002; });
  if (site->frame_times.size() < 2) throw Error(s.source, "key trajectory", "the trajectory yields fewer than 2 frames");

  // The motion must stay over the plan.
  const Eigen::Vector2d lo = site->planned.rasterMin();
  const Eigen::Vector2d hi = site->planned.rasterMax();
  for (const double t : site->frame_times) {
    const Eigen::Vector3d p = site->cameraPose(0, t).translation();
    if (p.x() < lo.x() || p.y() < lo.y() || p.x() > hi.x() || p.y() > hi.y()) {
      throw Error(s.source, "key trajectory",
                  "the trajectory leaves the plan's extent at t = " + std::to_string(t) + " (position " +
                      std::to_string(p.x()) + ", " + std::to_string(p.y()) + "; plan [" + std::to_string(lo.x()) +
                      ", " + std::to_string(hi.x()) + "] x [" + std::to_string(lo.y()) + ", " +
                      std::to_string(hi.y()) + "])");
    }
  }

  ImuSynthesisOptions imu;
  imu.noise = site->rig.rig.imu;
  imu.noise_scale = s.imu.noise_scale;
  imu.gravity = s.imu.gravity;
  std::mt19937_64 rng(s.seed * 0x94d049bb133111ebULL + 5);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 3; ++k) imu.initial_bias.gyro[k] = s.imu.gyro_bias_sigma * normal(rng);
  for (int k = 0; k < 3; ++k) imu.initial_bias.accel[k] = s.imu.accel_bias_sigma * normal(rng);
  // Start on the nanosecond grid of the IMU rate so stamps are exact multiples of the period.
  const double period = 1.0 / imu.noise.rate_hz;
  const double t0 = std::ceil(imu0 / period) * period;
  site->imu = synthesizeImu(site->trajectory, t0, imu1, imu, s.seed);

  // Initial pose: ground truth at the anchoring time, with the configured error.
  const double t_init = std::clamp(site->frame_times.front() + s.init_pose_time_offset_s, site->frame_times.front(),
                                   site->frame_times.back());
  // The init pose is stamped on a frame, as the Hilti files are: the first frame at or after t_init.
  const auto it = std::lower_bound(site->frame_times.begin(), site->frame_times.end(), t_init - 1e-6);
  const double t_frame = it == site->frame_times.end() ? site->frame_times.back() : *it;
  SE3 pose = site->cameraPose(0, t_frame);
  const InitPoseError& error = s.init_pose_error;
  double dyaw = error.yaw_sigma_deg * M_PI / 180.0 * normal(rng);
  Eigen::Vector3d dxy(error.xy_sigma_m * normal(rng), error.xy_sigma_m * normal(rng), 0);
  // Drawn only when asked for, so the Gaussian errors of existing scenarios stay as they were.
  if (error.xy_m > 0.0) {
    const double direction = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    dxy += error.xy_m * Eigen::Vector3d(std::cos(direction), std::sin(direction), 0.0);
  }
  if (error.yaw_deg > 0.0) dyaw += (std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0) * error.yaw_deg * M_PI / 180.0;
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  site->init_pose = {t_frame, SE3(Rz * pose.rotation(), pose.translation() + dxy)};
}

void buildGeometry(const Scenario& s, SimulatedSite* site) {
  site->as_built = site->planned;
  site->as_built.walls = site->planned.walls.clone();
  const AsBuiltEdits edits = applyAsBuiltDeviations(s.as_built, s.seed, &site->as_built);
  site->removed_faces = edits.removed_faces;
  site->offset_faces = edits.offset_faces;
  // Door cuts along the densely sampled camera path (both cameras and the IMU are within 5 cm).
  std::vector<Eigen::Vector2d> path;
  const double shift = site->rig.rig.camera(0).time_shift_s;
  for (double t = site->frame_times.front(); t <= site->frame_times.back(); t += 0.005) {
    path.push_back(site->trajectory.pose(t + shift).translation().head<2>());
  }
  site->doors = cutDoors(path, s.building.door_width_m, &site->as_built);
  const double z0 = s.building.floor_z_m;
  const double z1 = z0 + s.building.ceiling_height_m;
  extrudePlanWalls(cutWindows(site->as_built, site->windows), z0, z1, s.seed, &site->model);
  addSillsAndLintels(site->windows, s.building, &site->model);
  addFloorAndCeiling(site->as_built, z0, z1, &site->model);
  site->furnishing = furnishSite(site->as_built, path, site->doors, s.building, s.as_built, s.seed, &site->model);
}

}  // namespace

SE3 SimulatedSite::cameraPose(std::size_t camera, double t_cam) const {
  const RigCamera& c = rig.rig.camera(camera);
  return trajectory.pose(t_cam + c.time_shift_s) * c.T_imu_cam;
}

std::vector<StampedPose> SimulatedSite::groundTruth() const {
  std::vector<StampedPose> poses;
  poses.reserve(frame_times.size());
  for (const double t : frame_times) poses.push_back({t, cameraPose(0, t)});
  return poses;
}

SimulatedSite buildSimulatedSite(const Scenario& scenario, const std::string& work_dir) {
  SimulatedSite site;
  site.scenario = scenario;
  site.rig = loadSimRig(scenario.rig.calibration, scenario.rig.imu, scenario.rig.masks, scenario.rig.resolution_scale);
  loadPlan(scenario, work_dir, &site);
  buildMotion(scenario, &site);
  buildGeometry(scenario, &site);
  return site;
}

}  // namespace mvp::sim
