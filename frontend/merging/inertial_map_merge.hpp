#pragma once
// Inertial map merging (paper Sec. III-B): when tracking is lost and a new map starts, the last keyframe
// of the interrupted map is carried across the lost interval by IMU dead reckoning; compared with the
// first keyframe of the new map it gives the transform between the two map frames. Both maps are metric
// and gravity-aligned, so the transform is yaw + translation (the four unobservable degrees of freedom),
// applied once to the new map so that it continues in the first map's (plan-anchored) frame.
#include <vector>

#include "core/geometry/pose4dof.hpp"
#include "core/imu.hpp"
#include "core/imu_strapdown.hpp"
#include "frontend/map/map.hpp"

namespace mvp {

// `last` (its time, pose and velocity in the old map) dead-reckoned with `bias` through `samples`
// (time-sorted, covering [last.t, t]) to time `t`. Throws mvp::Error when the samples do not cover it.
NavState deadReckonTo(const NavState& last, const ImuBias& bias, const std::vector<ImuSample>& samples, double t,
                      const Eigen::Vector3d& gravity_world);

// T_old_new, the 4-DoF transform taking poses of the new map into the old map's frame: the new map's
// first keyframe `first_in_new` lands (in yaw and position) on `predicted_in_old`, the old map's last
// keyframe dead-reckoned to that keyframe's time.
Pose4Dof mergeTransform(const NavState& predicted_in_old, const SE3& first_in_new);

// The same for any one body pose known in both frames (`in_old`, `in_new`): the yaw of their difference
// and the shift that puts the new position on the old one (a tilt between them is left out).
Pose4Dof placeTransform(const SE3& in_old, const SE3& in_new);

// The same from the samples: `last_in_old` dead-reckoned to `t_first`, the time of `first_in_new`.
Pose4Dof inertialMergeTransform(const NavState& last_in_old, const ImuBias& bias, const std::vector<ImuSample>& samples,
                                const SE3& first_in_new, double t_first, const Eigen::Vector3d& gravity_world);

// Moves the whole map by `transform`, once: keyframe poses, velocities and plan-prior targets, point
// positions and viewing directions. Its internal geometry is unchanged.
void moveMapRigidly(Map& map, const Pose4Dof& transform);

}  // namespace mvp
