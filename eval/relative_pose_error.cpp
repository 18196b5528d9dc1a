#include "eval/relative_pose_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/so3.hpp"

namespace mvp::eval {

RelativePoseError relativePoseError(const std::vector<SE3>& reference, const std::vector<SE3>& estimate,
                                    double delta_m) {
  RelativePoseError result;
  result.delta_m = delta_m;
  const std::size_t n = std::min(reference.size(), estimate.size());
  if (n < 2) return result;
  // Path length of the reference from its first pose, so the partner of i is found by a search.
  std::vector<double> travelled(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    travelled[k] = travelled[k - 1] + (reference[k].translation() - reference[k - 1].translation()).norm();
  }
  std::vector<double> translation_errors;
  std::vector<double> rotation_errors;
  for (std::size_t i = 0; i < n; ++i) {
    const auto partner = std::lower_bound(travelled.begin() + static_cast<std::ptrdiff_t>(i), travelled.end(),
                                          travelled[i] + delta_m);
    if (partner == travelled.end()) break;  // later poses have even less path ahead
    const std::size_t j = static_cast<std::size_t>(partner - travelled.begin());
    const SE3 reference_motion = reference[i].inverse() * reference[j];
    const SE3 estimate_motion = estimate[i].inverse() * estimate[j];
    const SE3 error = reference_motion.inverse() * estimate_motion;
    translation_errors.push_back(error.translation().norm());
    rotation_errors.push_back(so3::log(error.quaternion()).norm() * 180.0 / std::numbers::pi);
  }
  result.translation_m = summarizeErrors(translation_errors);
  result.rotation_deg = summarizeErrors(rotation_errors);
  return result;
}

}  // namespace mvp::eval
