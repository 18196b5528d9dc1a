#pragma once
// Relative pose error over a travelled distance (RPE per 10 m): for each pose i, the first later pose j at
// which the reference has travelled at least `delta_m` along its path; the error is the difference of the
// relative motions, E = (G_i^-1 G_j)^-1 (S_i^-1 S_j). Independent of any global alignment, it measures
// local drift; pairs with no such j (the end of the run) are not counted.
#include <cstddef>
#include <vector>

#include "core/geometry/se3.hpp"
#include "eval/error_statistics.hpp"

namespace mvp::eval {

struct RelativePoseError {
  double delta_m = 10.0;
  ErrorStatistics translation_m;  // |translation of E|
  ErrorStatistics rotation_deg;   // rotation angle of E
};

// `reference` and `estimate` are paired poses (same length, same order).
RelativePoseError relativePoseError(const std::vector<SE3>& reference, const std::vector<SE3>& estimate,
                                    double delta_m);

}  // namespace mvp::eval
