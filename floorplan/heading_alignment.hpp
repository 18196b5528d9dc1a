#pragma once
// The initial heading from the plan's directions: when init_pose.tum's yaw is uncertain by a few degrees,
// every early wall is turned from its face by that same error, and at 10 m from the start 5 deg already put
// a wall 0.9 m off, beyond what the association accepts. Buildings are drawn along a few directions, so the
// turn that brings the detected walls' normals onto the plan's face normals (both point into free space,
// so opposite faces never mix) is the yaw error, measured by all walls together rather than by one fit.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "floorplan/wall_face.hpp"

namespace mvp {

struct HeadingAlignmentParams {
  double max_offset_rad = 0.26;      // searched turn, either way (the caller: 3 sigmas of the pose's yaw)
  double kernel_rad = 0.0175;        // 1 deg: a fitted wall's angle is good to about a degree
  double min_wall_length_m = 6.0;    // detected walls' summed length before a turn is estimated
  double agreement_rad = 0.035;      // 2 deg: a wall agrees with the plan's directions within this
  double min_agreement = 0.5;        // ... and at least this fraction of the walls' length must, after the turn
};

struct WallDirection {
  Eigen::Vector2d normal;  // unit, into free space, in the plan frame
  double length_m = 0.0;
};

struct HeadingAlignment {
  double offset_rad = 0.0;  // turn to add to the detected walls' azimuths (counter-clockwise positive)
  double agreement = 0.0;   // fraction of the walls' length within agreement_rad of a face after the turn
  double wall_length_m = 0.0;
};

// The turn in [-max, max] that best brings `walls` onto the directions of `faces` (each face weighted by
// its length, each wall by its own); nothing when the walls are too short in sum, the best turn is the
// range's end, or too few of them agree.
std::optional<HeadingAlignment> alignHeading(const std::vector<WallFace>& faces, const std::vector<WallDirection>& walls,
                                             const HeadingAlignmentParams& params);

}  // namespace mvp
