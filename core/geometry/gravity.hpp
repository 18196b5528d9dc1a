#pragma once
// Gravity alignment of the first IMU frame. The world is z-up; an accelerometer at rest measures the
// specific force, which points UP (+z world) with magnitude g.
#include <Eigen/Core>

namespace mvp {

// R_world_imu that maps the measured specific force onto +z world, with zero yaw (see pose4dof.hpp).
// Throws mvp::Error when the vector is zero or not finite.
Eigen::Matrix3d gravityAlignedRotation(const Eigen::Vector3d& specific_force_imu);
// The same tilt, turned to the given yaw.
Eigen::Matrix3d gravityAlignedRotation(const Eigen::Vector3d& specific_force_imu, double yaw);

// Angle between two gravity (or any) directions, radians in [0, pi]; accurate for tiny angles too.
double angleBetweenDirections(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace mvp
