#pragma once
// The Hilti 2026 per-run score: the mean over evaluated poses of min(100, 100 exp(-k err)), with k chosen
// so that an error of 10 m scores 1 (k = ln(100) / 10 = 0.46052), and 0 for a run whose coverage is
// below 99 %.
#include <vector>

namespace mvp::eval {

constexpr double kScoreDecayPerMetre = 0.46052;
constexpr double kMinimumCoverage = 0.99;

// Score of one pose with position error `error_m` (metres).
double poseScore(double error_m);

// Mean pose score of `errors_m`; 0 when coverage < kMinimumCoverage or there are no errors.
double runScore(const std::vector<double>& errors_m, double coverage);

}  // namespace mvp::eval
