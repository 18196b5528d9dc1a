#pragma once
// The simulated motion: a C2 trajectory of the IMU frame in the plan frame, on the IMU clock, made of
// two smoothing splines (position, and the sign-continuous quaternion normalized on evaluation).
// Every sensor of the simulator samples this one trajectory, so images, IMU and ground truth agree.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/se3.hpp"
#include "core/io/tum.hpp"
#include "sim/smoothing_spline.hpp"

namespace mvp::sim {

struct TrajectoryFitOptions {
  SplineFitOptions position{0.1, 1e-3, 0.03, 4};
  SplineFitOptions rotation{0.1, 1e-4, 0.0, 1};
};

struct MotionState {
  SE3 T_world_imu;
  Eigen::Vector3d omega_imu = Eigen::Vector3d::Zero();    // angular velocity in the IMU frame, rad/s
  Eigen::Vector3d accel_world = Eigen::Vector3d::Zero();  // second derivative of the IMU position, m/s^2
  Eigen::Vector3d velocity_world = Eigen::Vector3d::Zero();
};

class SmoothTrajectory {
 public:
  // Fits poses of the IMU frame, stamped on the IMU clock.
  static SmoothTrajectory fit(const std::vector<StampedPose>& imu_poses, const TrajectoryFitOptions& options);
  // Fits a reference of cam0 poses stamped on the camera clock (Hilti ground truth): each becomes the IMU
  // pose T_world_cam0 * T_cam0_imu at t_cam + time_shift_s.
  static SmoothTrajectory fitCam0Reference(const std::vector<StampedPose>& cam0_poses, const SE3& T_imu_cam0,
                                           double time_shift_s, const TrajectoryFitOptions& options);

  MotionState state(double t_imu) const;
  SE3 pose(double t_imu) const;
  double startTime() const { return position_.startTime(); }
  double endTime() const { return std::min(position_.endTime(), rotation_.endTime()); }

 private:
  SmoothingSpline position_;
  SmoothingSpline rotation_;  // quaternion (x, y, z, w), not normalized
};

}  // namespace mvp::sim
