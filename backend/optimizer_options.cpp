#include "backend/optimizer_options.hpp"

#include <limits>
#include <map>
#include <set>

namespace mvp {
namespace {

template <typename Enum>
Enum choose(const ConfigNode& node, const std::string& key, const std::map<std::string, Enum>& choices,
            Enum fallback) {
  if (!node.has(key)) return fallback;
  const std::string value = node.get<std::string>(key);
  const auto it = choices.find(value);
  if (it != choices.end()) return it->second;
  std::string known;
  for (const auto& [name, e] : choices) known += (known.empty() ? "" : ", ") + name;
  node.fail(key, "unknown value '" + value + "'; known: " + known);
}

void rejectUnknownKeys(const ConfigNode& node, const std::set<std::string>& known) {
  if (!node.yaml().IsMap()) return;
  for (const auto& entry : node.yaml()) {
    const std::string key = entry.first.Scalar();
    if (!known.count(key)) node.fail(key, "unknown solver option");
  }
}

}  // namespace

OptimizerOptions OptimizerOptions::fromConfig(const ConfigNode& node) {
  rejectUnknownKeys(node, {"linear_solver", "trust_region", "max_iterations", "threads", "max_time_s",
                           "function_tolerance", "gradient_tolerance", "parameter_tolerance", "verbose",
                           "covariance"});
  OptimizerOptions o;
  o.linear_solver = choose<ceres::LinearSolverType>(node, "linear_solver",
                                                    {{"sparse_schur", ceres::SPARSE_SCHUR},
                                                     {"sparse_normal_cholesky", ceres::SPARSE_NORMAL_CHOLESKY},
                                                     {"dense_schur", ceres::DENSE_SCHUR},
                                                     {"dense_qr", ceres::DENSE_QR},
                                                     {"iterative_schur", ceres::ITERATIVE_SCHUR}},
                                                    o.linear_solver);
  o.trust_region = choose<ceres::TrustRegionStrategyType>(
      node, "trust_region", {{"levenberg_marquardt", ceres::LEVENBERG_MARQUARDT}, {"dogleg", ceres::DOGLEG}},
      o.trust_region);
  o.covariance = choose<ceres::CovarianceAlgorithmType>(
      node, "covariance", {{"sparse_qr", ceres::SPARSE_QR}, {"dense_svd", ceres::DENSE_SVD}}, o.covariance);
  constexpr double kMax = std::numeric_limits<double>::max();
  o.max_iterations = node.getInRange<int>("max_iterations", o.max_iterations, 0, 100000);
  o.threads = node.getInRange<int>("threads", o.threads, 1, 256);
  o.max_time_s = node.getInRange<double>("max_time_s", o.max_time_s, 0.0, kMax);
  o.function_tolerance = node.getInRange<double>("function_tolerance", o.function_tolerance, 0.0, 1.0);
  o.gradient_tolerance = node.getInRange<double>("gradient_tolerance", o.gradient_tolerance, 0.0, 1.0);
  o.parameter_tolerance = node.getInRange<double>("parameter_tolerance", o.parameter_tolerance, 0.0, 1.0);
  o.verbose = node.get<bool>("verbose", o.verbose);
  return o;
}

ceres::Solver::Options OptimizerOptions::solverOptions() const {
  ceres::Solver::Options options;
  options.linear_solver_type = linear_solver;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.trust_region_strategy_type = trust_region;
  options.max_num_iterations = max_iterations;
  options.num_threads = threads;
  if (max_time_s > 0.0) options.max_solver_time_in_seconds = max_time_s;
  options.function_tolerance = function_tolerance;
  options.gradient_tolerance = gradient_tolerance;
  options.parameter_tolerance = parameter_tolerance;
  options.minimizer_progress_to_stdout = verbose;
  options.logging_type = verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  return options;
}

}  // namespace mvp
