#pragma once
// A factor's whitened squared error at the current values, for chi-square outlier tests outside the
// optimizer (pose optimization rounds, culling after bundle adjustment).
#include <optional>

#include "backend/values.hpp"
#include "factors/factor.hpp"

namespace mvp {

// nullopt when the factor cannot be evaluated there (e.g. a point that does not project).
std::optional<double> whitenedSquaredError(const Factor& factor, const Values& values);

}  // namespace mvp
