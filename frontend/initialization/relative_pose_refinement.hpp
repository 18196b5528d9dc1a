#pragma once
// Least-squares refinement of a relative pose on bearing correspondences. OpenGV's non-linear step
// minimizes an algebraic cost; this one minimizes the Sampson error of each correspondence on the
// sphere (to first order the angle its rays must move to meet), robustified by Huber, over rotation (3 DoF) and translation
// direction (2 DoF, the scale is not observable). Small dense Gauss-Newton, no solver library needed.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/se3.hpp"

namespace mvp {

// T_a_b: pose of view b in view a (its translation's length is kept); `huber_rad` is the Huber corner.
SE3 refineRelativePose(const SE3& T_a_b, const std::vector<Eigen::Vector3d>& bearings_a,
                       const std::vector<Eigen::Vector3d>& bearings_b, const std::vector<int>& inliers,
                       double huber_rad, int iterations = 30);

}  // namespace mvp
