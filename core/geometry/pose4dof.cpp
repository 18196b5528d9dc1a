#include "core/geometry/pose4dof.hpp"

#include <cmath>
#include <numbers>

namespace mvp {

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, kTwoPi);  // in [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

Eigen::Matrix3d rotationFromYaw(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

double yawOf(const Eigen::Quaterniond& q_world_body) {
  // With q = twist(z) * swing and the swing having no z component, q.w and q.z are proportional to the
  // twist's cos(yaw/2) and sin(yaw/2).
  const Eigen::Quaterniond q = q_world_body.normalized();
  return wrapAngle(2.0 * std::atan2(q.z(), q.w()));
}

double yawOf(const Eigen::Matrix3d& R_world_body) { return yawOf(Eigen::Quaterniond(R_world_body)); }

YawTilt splitYawTilt(const Eigen::Matrix3d& R_world_body) {
  YawTilt split;
  split.yaw = yawOf(R_world_body);
  split.tilt = rotationFromYaw(-split.yaw) * R_world_body;
  return split;
}

Pose4Dof Pose4Dof::fromSE3(const SE3& T) { return Pose4Dof{yawOf(T.quaternion()), T.translation()}; }

SE3 Pose4Dof::toSE3() const { return SE3(rotationFromYaw(yaw), t); }

Pose4Dof Pose4Dof::compose(const Pose4Dof& other) const {
  return Pose4Dof{wrapAngle(yaw + other.yaw), t + rotationFromYaw(yaw) * other.t};
}

Pose4Dof Pose4Dof::inverse() const { return Pose4Dof{wrapAngle(-yaw), -(rotationFromYaw(-yaw) * t)}; }

SE3 applyCorrection(const Pose4Dof& correction, const SE3& T) { return correction.toSE3() * T; }

}  // namespace mvp
