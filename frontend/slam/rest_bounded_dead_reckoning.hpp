#pragma once
// Dead reckoning back in time from a keyframe's state, bounded by the rests the walk came through. The
// frames before a map built late in a walk have only the IMU to place them, and its integration back
// from the map's first keyframe carries that keyframe's velocity error into every frame: 0.13 m/s on
// tour_floor_EG seed 2, 1.1 m at the start. When the IMU shows the device standing still before the
// walk, the velocity integrated back to that rest must be zero; what is left there is the velocity
// error, removed along the walk as a constant (the zero-velocity update of foot-mounted inertial
// navigation), and every frame of the rest keeps the pose where the walk began. Before the rest, the
// dead reckoning starts again from it at zero velocity, bounded by the rest before, and so on.
#include <memory>
#include <optional>

#include "core/geometry/se3.hpp"
#include "core/imu_strapdown.hpp"
#include "frontend/slam/imu_buffer.hpp"

namespace mvp {

class RestBoundedDeadReckoning {
 public:
  // `from` is the keyframe's state; rests are looked for back to `earliest_t`.
  RestBoundedDeadReckoning(const ImuBuffer& imu, const NavState& from, const ImuBias& bias,
                           const PreintegrationParams& params, double earliest_t);

  // The IMU pose at time t; nullopt when the IMU does not reach it.
  std::optional<SE3> poseAt(double t) const;
  // The end of the rest nearest before `from`, when one was found.
  std::optional<double> restEnd() const { return rest_end_; }
  // Its start: the dead reckoning before it starts from there at zero velocity.
  std::optional<double> restStart() const { return rest_start_; }

 private:
  const ImuBuffer& imu_;
  NavState from_;
  ImuBias bias_;
  Eigen::Vector3d gravity_;
  std::optional<double> rest_end_, rest_start_;
  Eigen::Vector3d velocity_error_ = Eigen::Vector3d::Zero();  // of `from`, seen at the rest
  Eigen::Vector3d rest_position_ = Eigen::Vector3d::Zero();
  std::unique_ptr<RestBoundedDeadReckoning> before_rest_;      // from the rest's start, back
};

}  // namespace mvp
