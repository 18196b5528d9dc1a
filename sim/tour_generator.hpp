#pragma once
// A generated walk through the plan's free space, as a person carries the rig on a site: standing still
// at the start (for the IMU initialization), walking at a steady pace with head turns and a small gait
// bob, turning in place now and then, corridor reversals, and passing through thin walls where the plan
// draws no doors (door cuts then open them). Output: cam0 poses in the plan frame at 100 Hz.
#include <vector>

#include "core/io/tum.hpp"
#include "floorplan/floor_plan.hpp"
#include "sim/scenario.hpp"

namespace mvp::sim {

// Poses of cam0 from `t0`, for at least `duration_s` (or the whole tour when the waypoints run out first).
std::vector<StampedPose> generateTour(const FloorPlan& plan, const TourParams& params, std::uint64_t seed, double t0,
                                      double duration_s, double floor_z);

// cam0 attitude for a heading (yaw, radians, from +x) and pitch of the optical axis above the horizon, with
// the sensor mounted upside down as on the Hilti rig (image down = world up).
Eigen::Matrix3d cam0Attitude(double yaw, double pitch);

}  // namespace mvp::sim
