#pragma once
// How firmly a relative_4dof edge of the plan pose graphs (Step 1 and Step 2) keeps what the
// visual-inertial estimate says about two keyframes: its error grows with the motion between them, so the
// sigmas do too. Between keyframes at rest the edge is stiff, and a correction bends the trajectory where
// the rig moved rather than pulling the resting keyframes apart (with one sigma per edge, a correction at
// 17 s moved the keyframes of the rest at the start of the demo 2-5 cm apart).
#include <utility>

#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"

namespace mvp {

struct RelativeEdgeSigmas {
  double yaw_rad = 0.0005;        // at rest
  double yaw_per_m = 0.001;       // rad per metre travelled between the keyframes
  double yaw_per_rad = 0.01;      // rad per radian turned
  double translation_m = 0.005;   // at rest
  double translation_per_m = 0.02;
  // A temporal edge over a map merge (inertial map merging): the two keyframes were joined by IMU dead
  // reckoning over the lost interval, not by tracking, and the merge can be off by this much.
  double seam_yaw_rad = 0.05;
  double seam_translation_m = 1.0;

  // {sigma_yaw, sigma_translation} of the edge between two keyframe poses; the seam's sigmas when the
  // edge joins the keyframes on either side of a merge seam by dead reckoning alone.
  std::pair<double, double> between(const SE3& T_world_i, const SE3& T_world_j, bool over_seam = false) const;

  // Keys relative_sigma_yaw, relative_yaw_per_m, relative_yaw_per_rad, relative_sigma_translation,
  // relative_translation_per_m, seam_sigma_yaw, seam_sigma_translation (all optional).
  static RelativeEdgeSigmas fromConfig(const ConfigNode& node);
};

}  // namespace mvp
