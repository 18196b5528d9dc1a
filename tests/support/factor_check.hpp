#pragma once
// The shared Jacobian check for factor plugins: the factor's cost-function Jacobians, carried through
// each variable's manifold (J_ambient * PlusJacobian), must match central differences of the residual
// along the manifold (r(Plus(x, +h e_k)) - r(Plus(x, -h e_k))) / 2h. Works for analytic and autodiff
// factors alike. Use EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, tolerance) in a test.
#include <gtest/gtest.h>

#include <ceres/manifold.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "backend/values.hpp"
#include "factors/factor.hpp"

namespace mvp::test {

struct JacobianCheck {
  bool ok = true;
  double worst_error = 0.0;  // max over entries of |analytic - numeric| / max(1, |numeric|)
  std::string message;       // the worst entry, for the failure message
  std::vector<Eigen::MatrixXd> analytic;  // per key, residuals x tangent
  std::vector<Eigen::MatrixXd> numeric;
};

// Throws when a key is missing from `values` or the cost function refuses to evaluate at them.
JacobianCheck checkFactorJacobians(const Factor& factor, const Values& values, double tolerance = 1e-6,
                                   double step = 1e-6);

// The factor's whitened residual at `values`.
Eigen::VectorXd evaluateFactor(const Factor& factor, const Values& values);

// The invariants every manifold must keep, at point x (on the manifold), tangent delta and second point
// y: Plus(x, 0) = x, Minus(x, x) = 0, Minus(Plus(x, delta), x) = delta, Plus(x, Minus(y, x)) = y, and
// PlusJacobian / MinusJacobian equal to numeric derivatives with MinusJacobian * PlusJacobian = I.
// Returns an empty string when they hold, else what failed.
std::string manifoldInvariantFailures(const ceres::Manifold& manifold, const Eigen::VectorXd& x,
                                      const Eigen::VectorXd& delta, const Eigen::VectorXd& y,
                                      double tolerance = 1e-8);

}  // namespace mvp::test

#define EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, tolerance)                                  \
  do {                                                                                              \
    const ::mvp::test::JacobianCheck mvp_check_ =                                                   \
        ::mvp::test::checkFactorJacobians((factor), (values), (tolerance));                         \
    EXPECT_TRUE(mvp_check_.ok) << (factor).type() << ": " << mvp_check_.message;                    \
  } while (false)
