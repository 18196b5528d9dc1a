#include "core/geometry/gravity.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"

namespace mvp {

Eigen::Matrix3d gravityAlignedRotation(const Eigen::Vector3d& specific_force_imu) {
  const double norm = specific_force_imu.norm();
  if (!std::isfinite(norm) || norm <= 0.0) {
    throw Error("gravity alignment", "", "the mean accelerometer vector is zero or not finite");
  }
  // The shortest rotation turns about a horizontal axis, so it already has zero yaw up to rounding;
  // removing the yaw explicitly makes that exact (and FromTwoVectors handles the upside-down case).
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(specific_force_imu, Eigen::Vector3d::UnitZ())
                                .toRotationMatrix();
  return splitYawTilt(R).tilt;
}

Eigen::Matrix3d gravityAlignedRotation(const Eigen::Vector3d& specific_force_imu, double yaw) {
  return rotationFromYaw(yaw) * gravityAlignedRotation(specific_force_imu);
}

double angleBetweenDirections(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // atan2 of |a x b| and a.b keeps full precision where acos of the dot product does not.
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace mvp
