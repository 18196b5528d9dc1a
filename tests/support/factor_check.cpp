#include "tests/support/factor_check.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "core/error.hpp"

namespace mvp::test {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Blocks {
  std::vector<std::vector<double>> data;
  std::vector<std::unique_ptr<ceres::Manifold>> manifolds;  // null for Euclidean variables
  std::vector<int> tangent_sizes;

  std::vector<const double*> pointers() const {
    std::vector<const double*> result;
    for (const auto& d : data) result.push_back(d.data());
    return result;
  }
};

Blocks blocksOf(const Factor& factor, const Values& values) {
  Blocks blocks;
  for (const Key& key : factor.keys()) {
    if (!values.contains(key)) throw Error("factor check", key.str(), "key " + key.str() + " is not in the values");
    const VariableType& type = values.type(key);
    const double* d = values.data(key);
    blocks.data.emplace_back(d, d + type.ambient_size);
    blocks.manifolds.push_back(type.make_manifold ? type.make_manifold() : nullptr);
    blocks.tangent_sizes.push_back(type.tangent_size);
  }
  return blocks;
}

Eigen::VectorXd residualAt(const ceres::CostFunction& cost, const Blocks& blocks) {
  Eigen::VectorXd r(cost.num_residuals());
  const std::vector<const double*> pointers = blocks.pointers();
  if (!cost.Evaluate(pointers.data(), r.data(), nullptr)) {
    throw Error("factor check", "", "the cost function refused to evaluate");
  }
  return r;
}

Eigen::MatrixXd plusJacobian(const Blocks& blocks, std::size_t k) {
  const int ambient = static_cast<int>(blocks.data[k].size());
  if (!blocks.manifolds[k]) return Eigen::MatrixXd::Identity(ambient, ambient);
  RowMatrix J(ambient, blocks.tangent_sizes[k]);
  blocks.manifolds[k]->PlusJacobian(blocks.data[k].data(), J.data());
  return J;
}

std::vector<double> plus(const Blocks& blocks, std::size_t k, const Eigen::VectorXd& delta) {
  std::vector<double> moved(blocks.data[k].size());
  if (blocks.manifolds[k]) {
    blocks.manifolds[k]->Plus(blocks.data[k].data(), delta.data(), moved.data());
  } else {
    for (std::size_t i = 0; i < moved.size(); ++i) moved[i] = blocks.data[k][i] + delta[static_cast<int>(i)];
  }
  return moved;
}

}  // namespace

Eigen::VectorXd evaluateFactor(const Factor& factor, const Values& values) {
  return residualAt(*factor.costFunction(), blocksOf(factor, values));
}

JacobianCheck checkFactorJacobians(const Factor& factor, const Values& values, double tolerance, double step) {
  const std::unique_ptr<ceres::CostFunction> cost = factor.costFunction();
  Blocks blocks = blocksOf(factor, values);
  const int m = cost->num_residuals();

  std::vector<RowMatrix> ambient;
  std::vector<double*> jacobian_pointers;
  for (const auto& d : blocks.data) {
    ambient.emplace_back(m, static_cast<int>(d.size()));
    jacobian_pointers.push_back(ambient.back().data());
  }
  Eigen::VectorXd r0(m);
  const std::vector<const double*> pointers = blocks.pointers();
  if (!cost->Evaluate(pointers.data(), r0.data(), jacobian_pointers.data())) {
    throw Error("factor check", "", "the cost function refused to evaluate with Jacobians");
  }

  JacobianCheck check;
  for (std::size_t k = 0; k < blocks.data.size(); ++k) {
    const int tangent = blocks.tangent_sizes[k];
    const Eigen::MatrixXd analytic = ambient[k] * plusJacobian(blocks, k);
    Eigen::MatrixXd numeric(m, tangent);
    const std::vector<double> base = blocks.data[k];
    for (int d = 0; d < tangent; ++d) {
      Eigen::VectorXd delta = Eigen::VectorXd::Zero(tangent);
      delta[d] = step;
      blocks.data[k] = plus(blocks, k, delta);
      const Eigen::VectorXd r_plus = residualAt(*cost, blocks);
      blocks.data[k] = base;
      blocks.data[k] = plus(blocks, k, -delta);
      const Eigen::VectorXd r_minus = residualAt(*cost, blocks);
      blocks.data[k] = base;
      numeric.col(d) = (r_plus - r_minus) / (2.0 * step);
    }
    for (int i = 0; i < m; ++i) {
      for (int d = 0; d < tangent; ++d) {
        const double error = std::abs(analytic(i, d) - numeric(i, d)) / std::max(1.0, std::abs(numeric(i, d)));
        if (error > check.worst_error) {
          check.worst_error = error;
          std::ostringstream text;
          text << "key " << factor.keys()[k].str() << " residual " << i << " tangent " << d << ": analytic "
               << analytic(i, d) << " vs numeric " << numeric(i, d) << " (relative error " << error << ")";
          check.message = text.str();
        }
      }
    }
    check.analytic.push_back(analytic);
    check.numeric.push_back(numeric);
  }
  check.ok = check.worst_error <= tolerance;
  if (check.ok) check.message = "worst relative error " + std::to_string(check.worst_error);
  return check;
}

}  // namespace mvp::test

namespace mvp::test {
namespace {

// Distance between two points of the manifold in its own sense (through Minus), so that equivalent
// representations (q and -q) count as equal.
double manifoldDistance(const ceres::Manifold& manifold, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd d(manifold.TangentSize());
  if (!manifold.Minus(a.data(), b.data(), d.data())) return INFINITY;
  return d.norm();
}

}  // namespace

std::string manifoldInvariantFailures(const ceres::Manifold& manifold, const Eigen::VectorXd& x,
                                      const Eigen::VectorXd& delta, const Eigen::VectorXd& y, double tolerance) {
  const int A = manifold.AmbientSize(), T = manifold.TangentSize();
  std::ostringstream failures;
  if (x.size() != A || y.size() != A || delta.size() != T) return "sizes do not match the manifold";
  Eigen::VectorXd moved(A), diff(T);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(T);
  manifold.Plus(x.data(), zero.data(), moved.data());
  if ((moved - x).norm() > tolerance) failures << "Plus(x, 0) != x; ";
  manifold.Minus(x.data(), x.data(), diff.data());
  if (diff.norm() > tolerance) failures << "Minus(x, x) != 0; ";
  manifold.Plus(x.data(), delta.data(), moved.data());
  manifold.Minus(moved.data(), x.data(), diff.data());
  if ((diff - delta).norm() > tolerance) failures << "Minus(Plus(x, d), x) != d (" << (diff - delta).norm() << "); ";
  manifold.Minus(y.data(), x.data(), diff.data());
  manifold.Plus(x.data(), diff.data(), moved.data());
  if (manifoldDistance(manifold, moved, y) > tolerance) failures << "Plus(x, Minus(y, x)) != y; ";

  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMatrix plus_jacobian(A, T), minus_jacobian(T, A);
  manifold.PlusJacobian(x.data(), plus_jacobian.data());
  manifold.MinusJacobian(x.data(), minus_jacobian.data());
  const double h = 1e-6;
  for (int k = 0; k < T; ++k) {
    Eigen::VectorXd step = Eigen::VectorXd::Zero(T), up(A), down(A);
    step[k] = h;
    manifold.Plus(x.data(), step.data(), up.data());
    step[k] = -h;
    manifold.Plus(x.data(), step.data(), down.data());
    if (((up - down) / (2 * h) - plus_jacobian.col(k)).norm() > 1e-6) failures << "PlusJacobian column " << k << "; ";
  }
  // MinusJacobian is the derivative of Minus(y, x) in y at y = x, checked along the manifold's own moves
  // (ambient directions off the manifold are undefined for Minus).
  if ((minus_jacobian * plus_jacobian - Eigen::MatrixXd::Identity(T, T)).norm() > 1e-9) {
    failures << "MinusJacobian * PlusJacobian != I; ";
  }
  return failures.str();
}

}  // namespace mvp::test
