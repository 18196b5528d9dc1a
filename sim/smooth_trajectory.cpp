#include "sim/smooth_trajectory.hpp"

#include "core/error.hpp"

namespace mvp::sim {

SmoothTrajectory SmoothTrajectory::fit(const std::vector<StampedPose>& imu_poses, const TrajectoryFitOptions& options) {
  if (imu_poses.size() < 4) throw Error("trajectory", "", "needs at least 4 poses to fit a spline");
  const auto n = static_cast<Eigen::Index>(imu_poses.size());
  std::vector<double> times(imu_poses.size());
  Eigen::MatrixXd positions(n, 3);
  Eigen::MatrixXd quaternions(n, 4);
  Eigen::Vector4d previous = Eigen::Vector4d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const StampedPose& p = imu_poses[static_cast<std::size_t>(i)];
    times[static_cast<std::size_t>(i)] = p.t;
    positions.row(i) = p.pose.translation().transpose();
    Eigen::Vector4d q = p.pose.quaternion().coeffs();  // x y z w
    // q and -q are one rotation: keep the sign continuous so the spline does not swing through zero.
    if (i > 0 && q.dot(previous) < 0) q = -q;
    quaternions.row(i) = q.transpose();
    previous = q;
  }
  SmoothTrajectory trajectory;
  trajectory.position_ = SmoothingSpline::fit(times, positions, options.position);
  trajectory.rotation_ = SmoothingSpline::fit(times, quaternions, options.rotation);
  return trajectory;
}

SmoothTrajectory SmoothTrajectory::fitCam0Reference(const std::vector<StampedPose>& cam0_poses, const SE3& T_imu_cam0,
                                                    double time_shift_s, const TrajectoryFitOptions& options) {
  std::vector<StampedPose> imu_poses;
  imu_poses.reserve(cam0_poses.size());
  const SE3 T_cam0_imu = T_imu_cam0.inverse();
  for (const StampedPose& p : cam0_poses) imu_poses.push_back({p.t + time_shift_s, p.pose * T_cam0_imu});
  return fit(imu_poses, options);
}

MotionState SmoothTrajectory::state(double t_imu) const {
  const Eigen::Vector4d q = rotation_.evaluate(t_imu, 0);
  const Eigen::Vector4d dq = rotation_.evaluate(t_imu, 1);
  const double norm = q.norm();
  const Eigen::Vector4d qn = q / norm;
  // Derivative of the normalized quaternion: the component of dq orthogonal to q, over |q|.
  const Eigen::Vector4d dqn = (dq - qn * qn.dot(dq)) / norm;
  const Eigen::Quaterniond unit(qn[3], qn[0], qn[1], qn[2]);
  const Eigen::Quaterniond rate(dqn[3], dqn[0], dqn[1], dqn[2]);
  // For unit q(t): dq/dt = 0.5 q (0, omega_body), so omega_body = 2 vec(conj(q) dq/dt).
  const Eigen::Quaterniond body = unit.conjugate() * rate;

  MotionState s;
  s.T_world_imu = SE3(unit, position_.evaluate(t_imu, 0));
  s.omega_imu = 2.0 * body.vec();
  s.velocity_world = position_.evaluate(t_imu, 1);
  s.accel_world = position_.evaluate(t_imu, 2);
  return s;
}

SE3 SmoothTrajectory::pose(double t_imu) const {
  const Eigen::Vector4d q = rotation_.evaluate(t_imu, 0).normalized();
  return SE3(Eigen::Quaterniond(q[3], q[0], q[1], q[2]), position_.evaluate(t_imu, 0));
}

}  // namespace mvp::sim
