#pragma once
// Summary statistics of a list of non-negative errors (APE, RPE), as reported in report.json.
#include <cstddef>
#include <vector>

namespace mvp::eval {

struct ErrorStatistics {
  std::size_t count = 0;
  double rmse = 0.0;
  double mean = 0.0;
  double median = 0.0;  // mean of the two middle values for an even count
  double max = 0.0;
};

// All zero for an empty list.
ErrorStatistics summarizeErrors(const std::vector<double>& errors);

}  // namespace mvp::eval
