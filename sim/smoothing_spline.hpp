#pragma once
// A uniform cubic B-spline in R^n fitted to noisy samples by penalized least squares (a smoothing spline):
// minimize  sum_i w_i |s(t_i) - y_i|^2 + lambda * integral |s''(t)|^2 dt,  with Huber re-weighting of the
// residuals so that isolated jumps in the samples are smoothed over instead of followed. The result is C2,
// so its second derivative (the synthetic accelerometer) is continuous rather than differentiated noise.
#include <Eigen/Core>
#include <vector>

namespace mvp::sim {

struct SplineFitOptions {
  double knot_spacing_s = 0.1;
  // Weight of the integrated squared second derivative, in (value units)^-2 s^3 relative to unit weights.
  double smoothness = 1e-4;
  // Residual (value units) beyond which a sample's weight decays as huber / |r|; <= 0 disables re-weighting.
  double huber_threshold = 0.0;
  int robust_iterations = 3;
};

class SmoothingSpline {
 public:
  SmoothingSpline() = default;
  // `values` has one row per sample, one column per dimension; times strictly increasing, at least 2.
  static SmoothingSpline fit(const std::vector<double>& times, const Eigen::MatrixXd& values,
                             const SplineFitOptions& options);
  // A spline through given control points (row j is control point j), first knot at `t0`.
  SmoothingSpline(double t0, double knot_spacing_s, Eigen::MatrixXd control_points);

  // The value (derivative 0), velocity (1) or acceleration (2) at t; t is clamped to [startTime, endTime].
  Eigen::VectorXd evaluate(double t, int derivative = 0) const;
  double startTime() const { return t0_; }
  double endTime() const;
  int dimension() const { return static_cast<int>(control_.cols()); }
  const Eigen::MatrixXd& controlPoints() const { return control_; }

 private:
  double t0_ = 0.0;
  double h_ = 1.0;
  Eigen::MatrixXd control_;  // (segments + 3) x dimension
};

}  // namespace mvp::sim
