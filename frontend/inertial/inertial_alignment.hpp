#pragma once
// Puts a visual map into the metric, gravity-aligned frame the inertial-only MAP found (the IMU
// initialization, and the rescaling of its refinements).
#include <Eigen/Core>
#include <vector>

#include "core/geometry/se3.hpp"
#include "frontend/inertial/inertial_initializer.hpp"
#include "frontend/map/map.hpp"

namespace mvp {

// Where the body pose T_visual_imu goes: scaled about the camera centre (the lever arm T_imu_cam is
// metric, the map's translations are not), then rotated by R_world_visual.
SE3 alignedPose(const SE3& T_visual_imu, const InertialInitResult& result, const Eigen::Vector3d& lever);

// The MAP's window (`window`, oldest first, as it was solved) takes the aligned poses, the MAP's
// velocities and bias; every map point is scaled and rotated. `newer` are keyframes tracking added after
// the window's newest (oldest first, each the IMU successor of the one before): they take the IMU's
// prediction from their predecessor, pose and velocity, not their tracked pose aligned.
void alignMapToInertial(Map& map, const std::vector<KeyFrameId>& window, const std::vector<KeyFrameId>& newer,
                        const InertialInitResult& result, const Eigen::Vector3d& lever);

}  // namespace mvp
