#include "sim/smoothing_spline.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace mvp::sim {
namespace {

// Uniform cubic B-spline basis weights of the 4 control points of a segment at u in [0, 1], and their
// first and second derivatives with respect to u.
Eigen::Vector4d basis(double u, int derivative) {
  const double u2 = u * u;
  const double u3 = u2 * u;
  switch (derivative) {
    case 0:
      return Eigen::Vector4d((1 - u) * (1 - u) * (1 - u), 3 * u3 - 6 * u2 + 4, -3 * u3 + 3 * u2 + 3 * u + 1, u3) / 6.0;
    case 1:
      return Eigen::Vector4d(-(1 - u) * (1 - u), 3 * u2 - 4 * u, -3 * u2 + 2 * u + 1, u2) / 2.0;
    case 2:
      return Eigen::Vector4d(1 - u, 3 * u - 2, -3 * u + 1, u);
    default:
      return Eigen::Vector4d(-1, 3, -3, 1);
  }
}

// Segment index and local parameter of t for a spline with `segments` segments.
void locate(double t, double t0, double h, int segments, int* segment, double* u) {
  const double s = std::clamp((t - t0) / h, 0.0, static_cast<double>(segments));
  *segment = std::min(static_cast<int>(std::floor(s)), segments - 1);
  *u = s - *segment;
}

}  // namespace

SmoothingSpline::SmoothingSpline(double t0, double knot_spacing_s, Eigen::MatrixXd control_points)
    : t0_(t0), h_(knot_spacing_s), control_(std::move(control_points)) {
  if (control_.rows() < 4 || !(h_ > 0)) throw Error("smoothing spline", "", "needs >= 4 control points, h > 0");
}

double SmoothingSpline::endTime() const { return t0_ + h_ * static_cast<double>(control_.rows() - 3); }

Eigen::VectorXd SmoothingSpline::evaluate(double t, int derivative) const {
  int segment = 0;
  double u = 0;
  locate(t, t0_, h_, static_cast<int>(control_.rows()) - 3, &segment, &u);
  const Eigen::Vector4d w = basis(u, derivative) / std::pow(h_, derivative);
  return (control_.middleRows(segment, 4).transpose() * w);
}

SmoothingSpline SmoothingSpline::fit(const std::vector<double>& times, const Eigen::MatrixXd& values,
                                     const SplineFitOptions& options) {
  const std::size_t n = times.size();
  if (n < 2 || static_cast<std::size_t>(values.rows()) != n) {
    throw Error("smoothing spline", "", "needs at least 2 samples and one value row per time");
  }
  const double h = options.knot_spacing_s;
  const double t0 = times.front();
  const int segments = std::max(1, static_cast<int>(std::ceil((times.back() - t0) / h - 1e-9)));
  const int m = segments + 3;
  const int dim = static_cast<int>(values.cols());

  // Curvature penalty: integral of |s''|^2 over each segment, exact for the piecewise-linear s''.
  // On a segment s'' = (1/h^2) sum_k b_k(u) c_k with b linear in u; integral_0^1 b b^T du * h.
  Eigen::Matrix4d curvature = Eigen::Matrix4d::Zero();
  {
    const Eigen::Vector4d b0 = basis(0.0, 2);
    const Eigen::Vector4d b1 = basis(1.0, 2);
    curvature = (b0 * b0.transpose() + b1 * b1.transpose()) / 3.0 +
                (b0 * b1.transpose() + b1 * b0.transpose()) / 6.0;
    curvature *= options.smoothness / std::pow(h, 3);
  }

  std::vector<int> segment_of(n);
  std::vector<Eigen::Vector4d> weights_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    double u = 0;
    locate(times[i], t0, h, segments, &segment_of[i], &u);
    weights_of[i] = basis(u, 0);
  }

  std::vector<double> sample_weight(n, 1.0);
  Eigen::MatrixXd control(m, dim);
  const int iterations = options.huber_threshold > 0 ? std::max(1, options.robust_iterations) : 1;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(n * 16 + static_cast<std::size_t>(segments) * 16 + static_cast<std::size_t>(m));
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, dim);
    for (std::size_t i = 0; i < n; ++i) {
      const int s = segment_of[i];
      const Eigen::Vector4d& w = weights_of[i];
      for (int a = 0; a < 4; ++a) {
        rhs.row(s + a) += sample_weight[i] * w[a] * values.row(static_cast<Eigen::Index>(i));
        for (int b = 0; b < 4; ++b) triplets.emplace_back(s + a, s + b, sample_weight[i] * w[a] * w[b]);
      }
    }
    for (int s = 0; s < segments; ++s) {
      for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) triplets.emplace_back(s + a, s + b, curvature(a, b));
      }
    }
    // A tiny ridge keeps control points without nearby samples (in gaps) determined.
    for (int j = 0; j < m; ++j) triplets.emplace_back(j, j, 1e-9);
    Eigen::SparseMatrix<double> normal(m, m);
    normal.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
    if (solver.info() != Eigen::Success) throw Error("smoothing spline", "", "normal equations are singular");
    control = solver.solve(rhs);

    if (iteration + 1 < iterations) {
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::VectorXd fitted = control.middleRows(segment_of[i], 4).transpose() * weights_of[i];
        const double r = (fitted.transpose() - values.row(static_cast<Eigen::Index>(i))).norm();
        sample_weight[i] = r <= options.huber_threshold ? 1.0 : options.huber_threshold / r;
      }
    }
  }
  return SmoothingSpline(t0, h, std::move(control));
}

}  // namespace mvp::sim
