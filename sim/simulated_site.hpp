#pragma once
// Everything a scenario defines before the first pixel is rendered: the planned and the as-built plan,
// the rig, the fitted motion and its camera stamps, the 3D site, the synthetic IMU. Shared by the
// dataset writer (`mvp_slam simulate`) and anything that renders on the fly.
#include <cstdint>
#include <string>
#include <vector>

#include "floorplan/floor_plan.hpp"
#include "sim/door_cuts.hpp"
#include "sim/imu_synthesis.hpp"
#include "sim/scenario.hpp"
#include "sim/sim_rig.hpp"
#include "sim/site_furnishing.hpp"
#include "sim/site_generator.hpp"
#include "sim/site_model.hpp"
#include "sim/smooth_trajectory.hpp"

namespace mvp::sim {

struct SimulatedSite {
  Scenario scenario;
  FloorPlan planned;
  FloorPlan as_built;
  std::string plan_path;                 // the plan file (generated into the output folder, or the scenario's)
  SimRig rig;
  SmoothTrajectory trajectory;           // IMU frame, IMU clock
  std::vector<double> frame_times;       // camera clock (the dataset's image stamps)
  std::vector<StampedPose> reference;    // a replay's input (cam0, camera clock); empty for tours
  SynthesizedImu imu;
  SiteModel model;
  std::vector<DoorCut> doors;
  std::vector<PlanRectangle> windows;    // facade openings of a procedural site (empty for real plans)
  FurnishingCounts furnishing;
  int removed_faces = 0;
  int offset_faces = 0;
  StampedPose init_pose;                 // cam0, perturbed by init_pose_error

  SE3 cameraPose(std::size_t camera, double t_cam) const;
  std::vector<StampedPose> groundTruth() const;  // cam0 at the frame times
};

// `work_dir` receives the generated plan files (floorplan.png/.dxf/.yaml) when the scenario generates one.
SimulatedSite buildSimulatedSite(const Scenario& scenario, const std::string& work_dir);

}  // namespace mvp::sim
