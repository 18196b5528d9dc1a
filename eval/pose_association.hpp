#pragma once
// Pairs reference (ground-truth) poses with estimated poses by timestamp, as the Hilti 2026 evaluation
// does: a reference pose is matched when an estimated pose lies within the tolerance (0.05 s), and each
// estimated pose serves at most one reference pose ("coverage = matched predicted poses / GT poses").
#include <cstddef>
#include <vector>

#include "core/io/tum.hpp"

namespace mvp::eval {

struct PosePair {
  std::size_t reference = 0;  // index into the reference trajectory
  std::size_t estimate = 0;   // index into the estimated trajectory
};

// Pairs sorted by reference index. Among all pairs within the tolerance the closest in time are taken
// first (greedy on |dt|, ties to the earlier reference pose).
// Only reference poses with index >= first_reference take part (the skipped head of the run).
std::vector<PosePair> associateByTime(const std::vector<StampedPose>& reference,
                                      const std::vector<StampedPose>& estimate, double max_dt_s,
                                      std::size_t first_reference = 0);

// Index of the first reference pose at or after reference.front().t + skip_s (reference.size() if none).
std::size_t firstEvaluatedPose(const std::vector<StampedPose>& reference, double skip_s);

}  // namespace mvp::eval
