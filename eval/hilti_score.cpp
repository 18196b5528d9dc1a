#include "eval/hilti_score.hpp"

#include <algorithm>
#include <cmath>

namespace mvp::eval {

double poseScore(double error_m) { return std::min(100.0, 100.0 * std::exp(-kScoreDecayPerMetre * error_m)); }

double runScore(const std::vector<double>& errors_m, double coverage) {
  if (coverage < kMinimumCoverage || errors_m.empty()) return 0.0;
  double sum = 0.0;
  for (double error : errors_m) sum += poseScore(error);
  return sum / static_cast<double>(errors_m.size());
}

}  // namespace mvp::eval
