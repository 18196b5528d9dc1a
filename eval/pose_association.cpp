#include "eval/pose_association.hpp"

#include <algorithm>
#include <cmath>

namespace mvp::eval {
namespace {

struct Candidate {
  double dt;
  std::size_t reference;
  std::size_t estimate;
};

}  // namespace

std::size_t firstEvaluatedPose(const std::vector<StampedPose>& reference, double skip_s) {
  if (reference.empty()) return 0;
  const double t_start = reference.front().t + skip_s;
  const auto it = std::lower_bound(reference.begin(), reference.end(), t_start,
                                   [](const StampedPose& pose, double t) { return pose.t < t; });
  return static_cast<std::size_t>(it - reference.begin());
}

std::vector<PosePair> associateByTime(const std::vector<StampedPose>& reference,
                                      const std::vector<StampedPose>& estimate, double max_dt_s,
                                      std::size_t first_reference) {
  // Every pair within the tolerance is a candidate, so that a reference pose whose nearest estimate is
  // taken by a closer reference pose can still fall back on the next one.
  std::vector<Candidate> candidates;
  for (std::size_t i = first_reference; i < reference.size(); ++i) {
    const double t = reference[i].t;
    auto it = std::lower_bound(estimate.begin(), estimate.end(), t - max_dt_s,
                               [](const StampedPose& pose, double value) { return pose.t < value; });
    for (; it != estimate.end() && it->t <= t + max_dt_s; ++it) {
      const double dt = std::abs(it->t - t);
      if (dt <= max_dt_s) candidates.push_back({dt, i, static_cast<std::size_t>(it - estimate.begin())});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.dt < b.dt; });
  std::vector<bool> reference_used(reference.size(), false);
  std::vector<bool> estimate_used(estimate.size(), false);
  std::vector<PosePair> pairs;
  for (const Candidate& c : candidates) {
    if (reference_used[c.reference] || estimate_used[c.estimate]) continue;
    reference_used[c.reference] = true;
    estimate_used[c.estimate] = true;
    pairs.push_back({c.reference, c.estimate});
  }
  std::sort(pairs.begin(), pairs.end(), [](const PosePair& a, const PosePair& b) { return a.reference < b.reference; });
  return pairs;
}

}  // namespace mvp::eval
