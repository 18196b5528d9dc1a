#include "sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/config/config.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {

double FastTurn::yawAt(double t) const {
  const double u = std::clamp((t - start_s) / duration_s, 0.0, 1.0);
  return angle_deg * M_PI / 180.0 * 0.5 * (1.0 - std::cos(M_PI * u));
}

namespace {

std::string resolvePath(const ConfigNode& node, const std::string& key, const fs::path& base, bool must_exist) {
  const std::string value = node.get<std::string>(key);
  if (value.empty()) node.fail(key, "path is empty");
  const fs::path resolved = fs::path(value).is_absolute() ? fs::path(value) : base / value;
  std::error_code ec;
  if (must_exist && !fs::exists(resolved, ec)) {
    node.fail(key, "file " + resolved.lexically_normal().string() + " does not exist" +
                       (value.find("shared/data") != std::string::npos
                            ? " (this scenario needs the ../shared/data folder of the development setup)"
                            : ""));
  }
  return resolved.lexically_normal().string();
}

std::uint64_t readSeed(const ConfigNode& node, const std::string& key, std::uint64_t fallback) {
  const long long value = node.get<long long>(key, static_cast<long long>(fallback));
  if (value < 0) node.fail(key, "seed must be >= 0");
  return static_cast<std::uint64_t>(value);
}

GeneratedSiteParams readGenerated(const ConfigNode& n) {
  GeneratedSiteParams p;
  p.seed = readSeed(n, "seed", p.seed);
  p.width_m = n.getInRange("width_m", p.width_m, 12.0, 120.0);
  p.depth_m = n.getInRange("depth_m", p.depth_m, 10.0, 80.0);
  p.column_spacing_m = n.getInRange("column_spacing_m", p.column_spacing_m, 3.0, 15.0);
  p.column_size_m = n.getInRange("column_size_m", p.column_size_m, 0.2, 1.0);
  p.exterior_thickness_m = n.getInRange("exterior_thickness_m", p.exterior_thickness_m, 0.1, 0.8);
  p.interior_thickness_m = n.getInRange("interior_thickness_m", p.interior_thickness_m, 0.05, 0.5);
  p.corridor_width_m = n.getInRange("corridor_width_m", p.corridor_width_m, 1.2, 5.0);
  return p;
}

PlanSource readPlan(const ConfigNode& root, const fs::path& base) {
  PlanSource plan;
  if (!root.has("floorplan")) root.fail("floorplan", "required key is missing");
  if (root.yaml()["floorplan"].IsScalar()) {
    plan.path = resolvePath(root, "floorplan", base, true);
    return plan;
  }
  const ConfigNode node = root.child("floorplan");
  if (node.has("generate") == node.has("path")) node.fail("", "give exactly one of 'path' and 'generate'");
  if (node.has("path")) plan.path = resolvePath(node, "path", base, true);
  else plan.generate = readGenerated(node.child("generate", true));
  return plan;
}

TourParams readTour(const ConfigNode& n) {
  TourParams t;
  t.speed_mps = n.getInRange("speed_mps", t.speed_mps, 0.2, 2.5);
  t.standing_s = n.getInRange("standing_s", t.standing_s, 0.0, 30.0);
  t.head_turn_deg = n.getInRange("head_turn_deg", t.head_turn_deg, 0.0, 90.0);
  t.turn_in_place_every_s = n.getInRange("turn_in_place_every_s", t.turn_in_place_every_s, 0.0, 600.0);
  t.start_turn_deg = n.getInRange("start_turn_deg", t.start_turn_deg, -3600.0, 3600.0);
  t.waypoints = n.getInRange("waypoints", t.waypoints, 2, 200);
  t.return_to_start = n.get<bool>("return_to_start", t.return_to_start);
  t.camera_height_m = n.getInRange("camera_height_m", t.camera_height_m, 0.3, 2.5);
  t.camera_pitch_deg = n.getInRange("camera_pitch_deg", t.camera_pitch_deg, -60.0, 60.0);
  t.clearance_m = n.getInRange("clearance_m", t.clearance_m, 0.2, 2.0);
  t.outline_gap_m = n.getInRange("outline_gap_m", t.outline_gap_m, 0.5, 20.0);
  t.seed = readSeed(n, "seed", 0);
  for (const ConfigNode& f : n.list("fast_turns", true)) {
    FastTurn turn;
    turn.start_s = f.getInRange("start_s", 0.0, 1e5);
    turn.angle_deg = f.getInRange("angle_deg", turn.angle_deg, -3600.0, 3600.0);
    turn.duration_s = f.getInRange("duration_s", turn.duration_s, 0.05, 60.0);
    t.fast_turns.push_back(turn);
  }
  return t;
}

void readFit(const ConfigNode& n, TrajectoryFitOptions* fit) {
  fit->position.knot_spacing_s = n.getInRange("knot_spacing_s", fit->position.knot_spacing_s, 0.02, 1.0);
  fit->rotation.knot_spacing_s = fit->position.knot_spacing_s;
  fit->position.smoothness = n.getInRange("position_smoothness", fit->position.smoothness, 0.0, 1.0);
  fit->rotation.smoothness = n.getInRange("rotation_smoothness", fit->rotation.smoothness, 0.0, 1.0);
  fit->position.huber_threshold = n.getInRange("huber_m", fit->position.huber_threshold, 0.0, 1.0);
}

TrajectorySource readTrajectory(const ConfigNode& root, const fs::path& base) {
  const ConfigNode node = root.child("trajectory");
  TrajectorySource trajectory;
  if (node.has("tum") == node.has("tour")) node.fail("", "give exactly one of 'tum' (replay) and 'tour' (generated)");
  if (node.has("tum")) trajectory.tum_path = resolvePath(node, "tum", base, true);
  else trajectory.tour = readTour(node.child("tour", true));
  readFit(node.child("fit", true), &trajectory.fit);
  return trajectory;
}

RigSource readRig(const ConfigNode& root, const fs::path& base) {
  const ConfigNode node = root.child("rig");
  RigSource rig;
  rig.calibration = resolvePath(node, "calibration", base, true);
  const fs::path beside = fs::path(rig.calibration).parent_path();
  rig.imu = node.has("imu") ? resolvePath(node, "imu", base, true) : (beside / "kalibr_imu_chain.yaml").string();
  std::error_code ec;
  if (!fs::exists(rig.imu, ec)) node.fail("imu", "no kalibr_imu_chain.yaml beside the calibration; name it");
  rig.masks = node.has("masks") ? resolvePath(node, "masks", base, true) : beside.string();
  rig.resolution_scale = node.getInRange("resolution_scale", rig.resolution_scale, 0.06, 1.0);
  rig.camera_rate_hz = node.getInRange("camera_rate_hz", rig.camera_rate_hz, 1.0, 120.0);
  return rig;
}

void readBuilding(const ConfigNode& n, BuildingParams* b) {
  b->floor_z_m = n.getInRange("floor_z_m", b->floor_z_m, -100.0, 100.0);
  b->ceiling_height_m = n.getInRange("ceiling_height_m", b->ceiling_height_m, 2.2, 10.0);
  b->door_width_m = n.getInRange("door_width_m", b->door_width_m, 0.6, 3.0);
  b->door_height_m = n.getInRange("door_height_m", b->door_height_m, 1.8, b->ceiling_height_m);
  b->window_sill_m = n.getInRange("window_sill_m", b->window_sill_m, 0.0, b->ceiling_height_m);
  b->window_head_m = n.getInRange("window_head_m", b->window_head_m, b->window_sill_m, b->ceiling_height_m);
}

void readAsBuilt(const ConfigNode& n, AsBuiltParams* a) {
  a->missing_interior_fraction = n.getInRange("missing_interior_fraction", a->missing_interior_fraction, 0.0, 1.0);
  a->offset_fraction = n.getInRange("offset_fraction", a->offset_fraction, 0.0, 1.0);
  a->offset_sigma_m = n.getInRange("offset_sigma_m", a->offset_sigma_m, 0.0, 0.5);
  a->clutter_per_100m2 = n.getInRange("clutter_per_100m2", a->clutter_per_100m2, 0.0, 50.0);
  a->props_per_100m2 = n.getInRange("props_per_100m2", a->props_per_100m2, 0.0, 50.0);
  a->scaffolds_per_100m2 = n.getInRange("scaffolds_per_100m2", a->scaffolds_per_100m2, 0.0, 20.0);
  a->pipes_per_100m2 = n.getInRange("pipes_per_100m2", a->pipes_per_100m2, 0.0, 20.0);
  a->path_clearance_m = n.getInRange("path_clearance_m", a->path_clearance_m, 0.2, 3.0);
}

void readAppearance(const ConfigNode& n, AppearanceParams* a) {
  a->texture_contrast = n.getInRange("texture_contrast", a->texture_contrast, 0.0, 3.0);
  a->lighting_variation = n.getInRange("lighting_variation", a->lighting_variation, 0.0, 0.9);
  a->noise_sigma = n.getInRange("noise_sigma", a->noise_sigma, 0.0, 30.0);
  a->shot_noise = n.getInRange("shot_noise", a->shot_noise, 0.0, 5.0);
  a->vignetting = n.getInRange("vignetting", a->vignetting, 0.0, 0.95);
  a->motion_blur_exposure_s = n.getInRange("motion_blur_exposure_s", a->motion_blur_exposure_s, 0.0, 0.05);
  a->labels = n.get<bool>("labels", a->labels);
  const ConfigNode noise = n.child("label_noise", true);
  a->label_noise.boundary_bleed_px = noise.getInRange("boundary_bleed_px", a->label_noise.boundary_bleed_px, 0.0, 100.0);
  a->label_noise.confusion_rate = noise.getInRange("confusion_rate", a->label_noise.confusion_rate, 0.0, 0.5);
  a->label_noise.blob_size_px = noise.getInRange("blob_size_px", a->label_noise.blob_size_px, 2.0, 500.0);
}

void readImu(const ConfigNode& n, ImuParams* i) {
  i->noise_scale = n.getInRange("noise_scale", i->noise_scale, 0.0, 100.0);
  i->gyro_bias_sigma = n.getInRange("gyro_bias_sigma", i->gyro_bias_sigma, 0.0, 1.0);
  i->accel_bias_sigma = n.getInRange("accel_bias_sigma", i->accel_bias_sigma, 0.0, 5.0);
  i->gravity = n.getInRange("gravity", i->gravity, 9.7, 9.9);
}

void readFaults(const ConfigNode& n, FaultParams* f) {
  for (const ConfigNode& d : n.list("dark", true)) {
    DarkInterval dark;
    dark.start_s = d.getInRange("start_s", 0.0, 1e5);
    dark.duration_s = d.getInRange("duration_s", 0.0, 1e5);
    dark.brightness = d.getInRange("brightness", dark.brightness, 0.0, 1.0);
    f->dark.push_back(dark);
  }
  for (const ConfigNode& d : n.list("textureless", true)) {
    TexturelessInterval plain;
    plain.start_s = d.getInRange("start_s", 0.0, 1e5);
    plain.duration_s = d.getInRange("duration_s", 0.0, 1e5);
    plain.contrast = d.getInRange("contrast", plain.contrast, 0.0, 1.0);
    f->textureless.push_back(plain);
  }
}

}  // namespace

bool FaultParams::isDark(double since_start_s, double* brightness) const {
  for (const DarkInterval& d : dark) {
    if (since_start_s >= d.start_s && since_start_s < d.start_s + d.duration_s) {
      *brightness = d.brightness;
      return true;
    }
  }
  return false;
}

const TexturelessInterval* FaultParams::texturelessAt(double since_start_s) const {
  for (const TexturelessInterval& t : textureless) {
    if (since_start_s >= t.start_s && since_start_s < t.start_s + t.duration_s) return &t;
  }
  return nullptr;
}

Scenario loadScenario(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path, "", "scenario file does not exist");
  const Config config = Config::load(path);
  const ConfigNode root = config.root();
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
  Scenario s;
  s.source = path;
  s.name = root.get<std::string>("name", fs::path(path).stem().string());
  root.get<std::string>("description", "");
  s.floorplan = readPlan(root, base);
  s.trajectory = readTrajectory(root, base);
  s.rig = readRig(root, base);
  if (root.has("start_time")) s.start_time = root.get<double>("start_time");
  if (root.has("duration_s")) s.duration_s = root.getInRange<double>("duration_s", 0.5, 1e5);
  s.seed = readSeed(root, "seed", s.seed);
  readBuilding(root.child("building", true), &s.building);
  readAsBuilt(root.child("as_built", true), &s.as_built);
  readAppearance(root.child("appearance", true), &s.appearance);
  readImu(root.child("imu", true), &s.imu);
  const ConfigNode init_error = root.child("init_pose_error", true);
  s.init_pose_error.xy_sigma_m = init_error.getInRange("xy_sigma_m", 0.0, 0.0, 10.0);
  s.init_pose_error.yaw_sigma_deg = init_error.getInRange("yaw_sigma_deg", 0.0, 0.0, 90.0);
  s.init_pose_error.xy_m = init_error.getInRange("xy_m", 0.0, 0.0, 100.0);
  s.init_pose_error.yaw_deg = init_error.getInRange("yaw_deg", 0.0, 0.0, 180.0);
  s.init_pose_time_offset_s = root.getInRange("init_pose_time_offset_s", s.init_pose_time_offset_s, 0.0, 1e4);
  readFaults(root.child("faults", true), &s.faults);
  config.rejectUnusedKeys();
  return s;
}

std::string resolveScenarioPath(const std::string& name_or_path, const std::string& scenario_dir) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  const fs::path builtin = fs::path(scenario_dir) / (name_or_path + ".yaml");
  if (fs::is_regular_file(builtin, ec)) return builtin.string();
  throw Error(name_or_path, "", "no such scenario file, and no built-in scenario of this name in " + scenario_dir);
}

}  // namespace mvp::sim
