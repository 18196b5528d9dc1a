#pragma once
// Solver settings of one optimization, from YAML:
//   linear_solver: sparse_schur | sparse_normal_cholesky | dense_schur | dense_qr | iterative_schur
//   trust_region: levenberg_marquardt | dogleg
//   max_iterations: 50, threads: 1, max_time_s: 0 (no limit),
//   function_tolerance: 1e-6, gradient_tolerance: 1e-10, parameter_tolerance: 1e-8,
//   verbose: false, covariance: sparse_qr | dense_svd
// Sparse solvers use SuiteSparse. Unknown keys are an error.
#include <ceres/solver.h>
#include <ceres/types.h>

#include <string>

#include "core/config/config.hpp"

namespace mvp {

struct OptimizerOptions {
  ceres::LinearSolverType linear_solver = ceres::SPARSE_SCHUR;
  ceres::TrustRegionStrategyType trust_region = ceres::LEVENBERG_MARQUARDT;
  int max_iterations = 50;
  int threads = 1;
  double max_time_s = 0.0;
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  bool verbose = false;
  ceres::CovarianceAlgorithmType covariance = ceres::SPARSE_QR;

  static OptimizerOptions fromConfig(const ConfigNode& node);
  ceres::Solver::Options solverOptions() const;
};

}  // namespace mvp
