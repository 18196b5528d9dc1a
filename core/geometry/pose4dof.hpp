#pragma once
// 4-DoF pose helpers for a z-up world: with gravity known, roll and pitch are observable and only yaw
// and translation drift, so loop closures and plan corrections act on (yaw, t) alone.
//
// Yaw is the twist about world z in the decomposition R = Rz(yaw) * R_tilt, where R_tilt rotates about
// a horizontal axis (swing-twist). Unlike the ZYX Euler yaw it has no singularity when a body axis points
// up (IMUs are often mounted that way); it is undefined only for a body turned fully upside down.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/se3.hpp"

namespace mvp {

// The angle wrapped into (-pi, pi].
double wrapAngle(double angle);

Eigen::Matrix3d rotationFromYaw(double yaw);
double yawOf(const Eigen::Quaterniond& q_world_body);
double yawOf(const Eigen::Matrix3d& R_world_body);

struct YawTilt {
  double yaw = 0.0;
  Eigen::Matrix3d tilt = Eigen::Matrix3d::Identity();  // R = rotationFromYaw(yaw) * tilt
};
YawTilt splitYawTilt(const Eigen::Matrix3d& R_world_body);

struct Pose4Dof {
  double yaw = 0.0;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  // The yaw and translation of T; its tilt is dropped.
  static Pose4Dof fromSE3(const SE3& T);
  SE3 toSE3() const;
  Pose4Dof compose(const Pose4Dof& other) const;  // this * other
  Pose4Dof inverse() const;
};

// correction * T: turns T about world z and shifts it, keeping its roll and pitch.
SE3 applyCorrection(const Pose4Dof& correction, const SE3& T);

}  // namespace mvp
