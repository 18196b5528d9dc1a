#pragma once
// Least-squares rigid alignment without scale (Umeyama 1991 with the scale fixed to 1): the SE3 T that
// minimizes sum |T * source_i - target_i|^2. This is the SLAM-task alignment of the Hilti evaluation.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/geometry/se3.hpp"

namespace mvp::eval {

// Empty when there are fewer than 3 pairs, the lists differ in size, or the points are all on one line
// (the rotation about that line is then not determined); callers report that naming the file.
std::optional<SE3> alignRigid(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target);

}  // namespace mvp::eval
