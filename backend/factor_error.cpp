#include "backend/factor_error.hpp"

#include <Eigen/Core>
#include <vector>

namespace mvp {

std::optional<double> whitenedSquaredError(const Factor& factor, const Values& values) {
  const std::unique_ptr<ceres::CostFunction> cost = factor.costFunction();
  std::vector<const double*> blocks;
  for (Key key : factor.keys()) blocks.push_back(values.data(key));
  Eigen::VectorXd r(cost->num_residuals());
  if (!cost->Evaluate(blocks.data(), r.data(), nullptr) || !r.allFinite()) return std::nullopt;
  return r.squaredNorm();
}

}  // namespace mvp
