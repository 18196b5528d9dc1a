#pragma once
// Turns a FactorGraph over Values into a ceres::Problem, solves it in place and, on request, gives
// marginal covariances. The graph is checked first: every key a factor uses must exist in the Values
// with the storage size the factor expects, every non-Euclidean variable type needs a manifold and
// every factor must evaluate to a finite residual at the initial values; failures are mvp::Error
// naming the factor and the key.
#include <ceres/covariance.h>
#include <ceres/problem.h>

#include <Eigen/Core>
#include <map>
#include <set>
#include <memory>
#include <string>
#include <vector>

#include "backend/factor_graph.hpp"
#include "backend/optimizer_options.hpp"
#include "backend/values.hpp"

namespace mvp {

struct OptimizationSummary {
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  bool usable = false;     // Ceres' IsSolutionUsable()
  bool converged = false;  // terminated by a tolerance, not by an iteration/time limit or failure
  double solve_time_s = 0.0;
  std::size_t residual_blocks = 0;
  std::size_t parameter_blocks = 0;
  std::string report;  // Ceres' BriefReport()
};

class Optimizer {
 public:
  explicit Optimizer(OptimizerOptions options = {});
  ~Optimizer();

  // Optimizes `values` in place. The problem (on the optimizer's own copy of the variables) is kept for
  // marginalCovariance() until the next optimize().
  OptimizationSummary optimize(const FactorGraph& graph, Values& values);

  // Tangent-space covariance of `key` (ceres::Covariance) at the last solution. Throws mvp::Error when
  // nothing was optimized, the key is fixed or not in the problem, or the problem is rank deficient.
  Eigen::MatrixXd marginalCovariance(Key key);

  const OptimizerOptions& options() const { return options_; }

 private:
  void build(const FactorGraph& graph, Values& values);
  ceres::Manifold* manifoldFor(Key key, const VariableType& type);
  void setSchurOrdering(const FactorGraph& graph, ceres::Solver::Options* options) const;
  void copyIntoArena(const FactorGraph& graph, const Values& values);
  void copyOutOfArena(Values& values) const;

  OptimizerOptions options_;
  std::unique_ptr<ceres::Problem> problem_;
  std::map<const VariableType*, std::unique_ptr<ceres::Manifold>> manifolds_;
  std::vector<double> arena_;  // the variables the problem solves, in the order the factors first use them
  std::map<Key, std::size_t> arena_offsets_;
  std::map<Key, double*> blocks_;
  std::set<Key> fixed_;
};

}  // namespace mvp
