#include "backend/optimizer.hpp"

#include <ceres/solver.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace mvp {
namespace {

std::string describe(FactorId id, const Factor& factor) {
  std::string keys;
  for (const Key& key : factor.keys()) keys += (keys.empty() ? "" : ",") + key.str();
  return "factor #" + std::to_string(id) + " (" + factor.type() + " on " + keys + ")";
}

// Evaluates one cost function at the current values; false when it refuses or returns a non-finite value.
bool evaluatesFinite(const ceres::CostFunction& cost, const std::vector<double*>& blocks) {
  std::vector<double> residuals(cost.num_residuals());
  if (!cost.Evaluate(blocks.data(), residuals.data(), nullptr)) return false;
  for (double r : residuals) {
    if (!std::isfinite(r)) return false;
  }
  return true;
}

bool isSchur(ceres::LinearSolverType type) {
  return type == ceres::SPARSE_SCHUR || type == ceres::DENSE_SCHUR || type == ceres::ITERATIVE_SCHUR;
}

}  // namespace

Optimizer::Optimizer(OptimizerOptions options) : options_(options) {}
Optimizer::~Optimizer() = default;

ceres::Manifold* Optimizer::manifoldFor(Key key, const VariableType& type) {
  if (!type.make_manifold) {
    if (type.ambient_size != type.tangent_size) {
      throw Error("optimizer", key.str(),
                  "variable " + key.str() + " of type '" + type.name + "' stores " +
                      std::to_string(type.ambient_size) + " numbers for " + std::to_string(type.tangent_size) +
                      " degrees of freedom but has no manifold");
    }
    return nullptr;
  }
  auto& slot = manifolds_[&type];
  if (!slot) slot = type.make_manifold();
  if (!slot || slot->AmbientSize() != type.ambient_size || slot->TangentSize() != type.tangent_size) {
    throw Error("optimizer", key.str(), "the manifold of type '" + type.name + "' does not match its sizes");
  }
  return slot.get();
}

void Optimizer::copyIntoArena(const FactorGraph& graph, const Values& values) {
  // Ceres orders the blocks of an elimination group by their address, and the order of the Schur
  // complement's sums follows. One buffer, filled in the order the factors first use the variables, makes
  // that order (and so every bit of the solution) independent of where the heap put each variable.
  arena_offsets_.clear();
  std::size_t size = 0;
  for (const auto& [id, factor] : graph.factors()) {
    for (const Key& key : factor->keys()) {
      if (!values.contains(key) || arena_offsets_.count(key)) continue;
      arena_offsets_[key] = size;
      size += static_cast<std::size_t>(values.type(key).ambient_size);
    }
  }
  arena_.assign(size, 0.0);
  for (const auto& [key, offset] : arena_offsets_) {
    const double* source = values.data(key);
    std::copy(source, source + values.type(key).ambient_size, arena_.begin() + static_cast<std::ptrdiff_t>(offset));
  }
}

void Optimizer::copyOutOfArena(Values& values) const {
  for (const auto& [key, offset] : arena_offsets_) {
    const auto first = arena_.begin() + static_cast<std::ptrdiff_t>(offset);
    std::copy(first, first + values.type(key).ambient_size, values.data(key));
  }
}

void Optimizer::build(const FactorGraph& graph, Values& values) {
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_ = std::make_unique<ceres::Problem>(problem_options);
  blocks_.clear();
  fixed_.clear();
  for (const Key& key : graph.fixedKeys()) {
    if (!values.contains(key)) throw Error("optimizer", key.str(), "fixed variable " + key.str() + " is not in the values");
  }
  copyIntoArena(graph, values);
  for (const auto& [id, factor] : graph.factors()) {
    std::unique_ptr<ceres::CostFunction> cost = factor->costFunction();
    const std::vector<int32_t>& sizes = cost->parameter_block_sizes();
    if (sizes.size() != factor->keys().size()) {
      throw Error("optimizer", describe(id, *factor), "cost function has " + std::to_string(sizes.size()) +
                                                          " parameter blocks for " +
                                                          std::to_string(factor->keys().size()) + " keys");
    }
    std::vector<double*> blocks;
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      const Key key = factor->keys()[k];
      if (!values.contains(key)) {
        throw Error("optimizer", describe(id, *factor), "key " + key.str() + " is not in the values");
      }
      const VariableType& type = values.type(key);
      if (type.ambient_size != sizes[k]) {
        throw Error("optimizer", describe(id, *factor),
                    "key " + key.str() + " is a '" + type.name + "' of " + std::to_string(type.ambient_size) +
                        " numbers, the factor expects " + std::to_string(sizes[k]));
      }
      double* data = arena_.data() + arena_offsets_.at(key);
      if (!blocks_.count(key)) {
        problem_->AddParameterBlock(data, type.ambient_size, manifoldFor(key, type));
        if (graph.isFixed(key)) {
          problem_->SetParameterBlockConstant(data);
          fixed_.insert(key);
        }
        blocks_[key] = data;
      }
      blocks.push_back(data);
    }
    if (!evaluatesFinite(*cost, blocks)) {
      throw Error("optimizer", describe(id, *factor),
                  "residual is not finite at the initial values (NaN measurement or variable, or a point the "
                  "camera cannot project)");
    }
    problem_->AddResidualBlock(cost.release(), factor->loss().release(), blocks);
  }
}

void Optimizer::setSchurOrdering(const FactorGraph& graph, ceres::Solver::Options* options) const {
  // Points go first (eliminated) when no factor joins two of them; otherwise Ceres picks the ordering.
  for (const auto& [id, factor] : graph.factors()) {
    int points = 0;
    for (const Key& key : factor->keys()) points += key.symbol() == 'L' ? 1 : 0;
    if (points > 1) return;
  }
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  bool any_point = false;
  for (const auto& [key, data] : blocks_) {
    const bool point = key.symbol() == 'L' && !fixed_.count(key);
    any_point = any_point || point;
    ordering->AddElementToGroup(data, point ? 0 : 1);
  }
  if (any_point) options->linear_solver_ordering = ordering;
}

OptimizationSummary Optimizer::optimize(const FactorGraph& graph, Values& values) {
  build(graph, values);
  ceres::Solver::Options options = options_.solverOptions();
  if (isSchur(options.linear_solver_type)) setSchurOrdering(graph, &options);
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(options, problem_.get(), &ceres_summary);
  copyOutOfArena(values);
  OptimizationSummary summary;
  summary.initial_cost = ceres_summary.initial_cost;
  summary.final_cost = ceres_summary.final_cost;
  summary.iterations = static_cast<int>(ceres_summary.iterations.size());
  summary.usable = ceres_summary.IsSolutionUsable();
  summary.converged = ceres_summary.termination_type == ceres::CONVERGENCE;
  summary.solve_time_s = ceres_summary.total_time_in_seconds;
  summary.residual_blocks = static_cast<std::size_t>(problem_->NumResidualBlocks());
  summary.parameter_blocks = static_cast<std::size_t>(problem_->NumParameterBlocks());
  summary.report = ceres_summary.BriefReport();
  if (!ceres_summary.message.empty() && !summary.usable) summary.report += " (" + ceres_summary.message + ")";
  return summary;
}

Eigen::MatrixXd Optimizer::marginalCovariance(Key key) {
  if (!problem_) throw Error("optimizer", key.str(), "no problem has been optimized yet");
  const auto it = blocks_.find(key);
  if (it == blocks_.end()) throw Error("optimizer", key.str(), "variable " + key.str() + " is not in the problem");
  if (fixed_.count(key)) throw Error("optimizer", key.str(), "variable " + key.str() + " is fixed: no covariance");
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = options_.covariance;
  covariance_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  covariance_options.num_threads = options_.threads;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> pairs = {{it->second, it->second}};
  if (!covariance.Compute(pairs, problem_.get())) {
    throw Error("optimizer", key.str(), "covariance cannot be computed (rank-deficient problem: fix a gauge)");
  }
  const int size = problem_->ParameterBlockTangentSize(it->second);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block(size, size);
  covariance.GetCovarianceBlockInTangentSpace(it->second, it->second, block.data());
  return block;
}

}  // namespace mvp
