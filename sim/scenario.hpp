#pragma once
// A simulation scenario (docs/scenarios.md): which plan, which motion, which rig, and how the synthetic
// site deviates from the plan and looks. Loaded from YAML with checked keys; relative paths resolve
// against the YAML file's folder. Every default is the realistic, site-like setting.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/se3.hpp"
#include "sim/smooth_trajectory.hpp"

namespace mvp::sim {

struct GeneratedSiteParams {
  std::uint64_t seed = 1;
  double width_m = 36.0;          // building footprint
  double depth_m = 22.0;
  double column_spacing_m = 7.2;
  double column_size_m = 0.4;
  double exterior_thickness_m = 0.3;
  double interior_thickness_m = 0.12;
  double corridor_width_m = 2.2;
};

struct PlanSource {
  std::string path;                         // PNG (Hilti convention) or DXF; empty when generated
  std::optional<GeneratedSiteParams> generate;
};

// Fault injection on a generated tour: a whip turn, angle_deg about the vertical in duration_s from
// start_s (a smooth 1 - cos profile, peak rate angle * pi / (2 duration)), walking or standing on as before.
struct FastTurn {
  double start_s = 0.0;
  double angle_deg = 360.0;
  double duration_s = 1.0;
  // The yaw it has added by time t (seconds from the tour's start).
  double yawAt(double t) const;
};

struct TourParams {
  double speed_mps = 1.0;         // walking speed
  double standing_s = 6.0;        // standing still at the start, past the 5 s anchoring time of init_pose.tum
  double head_turn_deg = 25.0;    // amplitude of looking around while walking
  double turn_in_place_every_s = 25.0;
  // Turned in place at the start, at the in-place rate, while standing (the start that gives the
  // initialization no parallax but the lever arm's); 0: the start is at rest.
  double start_turn_deg = 0.0;
  int waypoints = 8;              // random room/corridor points visited
  // The walk ends where it started, so it revisits its first place (a loop for place recognition).
  bool return_to_start = false;
  double camera_height_m = 1.25;
  double camera_pitch_deg = 20.0; // cam0 optical axis above the horizon (the Hilti runs: ~20 deg)
  double clearance_m = 0.5;       // minimum distance of the path from walls
  // Openings of the building's outline narrower than this are closed when telling inside from outside
  // (facades drawn with open windows, ~2 m); a level open by a vehicle ramp needs more.
  double outline_gap_m = 3.0;
  std::uint64_t seed = 0;         // 0: the scenario seed
  std::vector<FastTurn> fast_turns;
};

struct TrajectorySource {
  std::string tum_path;                     // replay of cam0 in the plan frame
  std::optional<TourParams> tour;
  TrajectoryFitOptions fit;
};

struct RigSource {
  std::string calibration;   // kalibr_imucam_chain.yaml
  std::string imu;           // kalibr_imu_chain.yaml
  std::string masks;         // folder of mask_cam<i>.png (may hold none: masks come from the model)
  double resolution_scale = 0.5;
  double camera_rate_hz = 30.0;  // generated tours; replays render at the reference's stamps
};

struct BuildingParams {
  double floor_z_m = 0.0;
  double ceiling_height_m = 3.0;
  double door_width_m = 1.0;
  double door_height_m = 2.1;
  double window_sill_m = 0.9;   // above the floor (procedural site's facade windows)
  double window_head_m = 2.3;
};

struct AsBuiltParams {
  double missing_interior_fraction = 0.15;  // planned interior wall faces not built yet
  double offset_fraction = 0.2;             // interior walls built off their planned line
  double offset_sigma_m = 0.04;
  double clutter_per_100m2 = 2.5;           // material stacks, boxes, pallets
  double props_per_100m2 = 1.5;             // clusters of shoring props
  double scaffolds_per_100m2 = 0.3;         // scaffold frames in front of walls
  double pipes_per_100m2 = 0.4;             // ducts and pipes under the ceiling
  double path_clearance_m = 0.6;            // clutter keeps this far from the camera path
};

struct LabelNoiseParams {
  double boundary_bleed_px = 6.0;   // wall <-> floor/ceiling bleed-through band (max width, pixels)
  double confusion_rate = 0.03;     // fraction of the image in blobs with a wrong class
  double blob_size_px = 25.0;
};

struct AppearanceParams {
  double texture_contrast = 1.0;
  double lighting_variation = 0.35;  // relative brightness change between areas
  double noise_sigma = 2.5;          // read noise, 8-bit levels
  double shot_noise = 0.15;          // variance per level
  double vignetting = 0.45;          // brightness loss at the image circle
  double motion_blur_exposure_s = 0.0;  // 0: no motion blur
  bool labels = true;
  LabelNoiseParams label_noise;
};

struct ImuParams {
  double noise_scale = 1.0;
  double gyro_bias_sigma = 0.003;    // rad/s, initial bias (BMI085-like after warm-up)
  double accel_bias_sigma = 0.04;    // m/s^2
  double gravity = 9.81;
};

// Faults injected into the rendered sequence, to exercise losing and recovering the track.
struct DarkInterval {
  double start_s = 0.0;      // after the first frame
  double duration_s = 0.0;
  double brightness = 0.02;  // what is left of the image: the lights going out, not a black test card
};
// Every surface loses its texture for a while (a stretch of fresh plaster and paint all round): only the
// geometry's edges, the lamps, the openings and the shading are left to track.
struct TexturelessInterval {
  double start_s = 0.0;    // after the first frame
  double duration_s = 0.0;
  double contrast = 0.0;   // the surfaces' texture contrast meanwhile (appearance.texture_contrast)
};
struct FaultParams {
  std::vector<DarkInterval> dark;
  std::vector<TexturelessInterval> textureless;
  bool isDark(double since_start_s, double* brightness) const;
  // The textureless interval `since_start_s` falls in, if any.
  const TexturelessInterval* texturelessAt(double since_start_s) const;
};

struct InitPoseError {
  double xy_sigma_m = 0.0;
  double yaw_sigma_deg = 0.0;
  // An error of exactly this size on top, in a seeded random direction and sign: "off by 0.5 m and 5 deg".
  double xy_m = 0.0;
  double yaw_deg = 0.0;
};

struct Scenario {
  std::string source;             // the YAML file
  std::string name;
  PlanSource floorplan;
  TrajectorySource trajectory;
  RigSource rig;
  std::optional<double> start_time;
  std::optional<double> duration_s;
  std::uint64_t seed = 1;
  BuildingParams building;
  AsBuiltParams as_built;
  AppearanceParams appearance;
  ImuParams imu;
  InitPoseError init_pose_error;
  double init_pose_time_offset_s = 5.0;
  FaultParams faults;
};

// Loads and checks a scenario file; throws mvp::Error naming the file and the key.
Scenario loadScenario(const std::string& path);
// `name_or_path`: a YAML path, or the name of a built-in scenario in `scenario_dir` (configs/scenarios).
std::string resolveScenarioPath(const std::string& name_or_path, const std::string& scenario_dir);

}  // namespace mvp::sim
