#include "sim/smoothing_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mvp::sim {
namespace {

TEST(SmoothingSpline, FollowsASmoothSignalAndItsDerivatives) {
  std::vector<double> t;
  Eigen::MatrixXd y(301, 1);
  for (int i = 0; i <= 300; ++i) {
    t.push_back(0.01 * i);
    y(i, 0) = std::sin(2.0 * t.back());
  }
  const SmoothingSpline s = SmoothingSpline::fit(t, y, {0.05, 1e-8, 0.0, 1});
  for (double x = 0.2; x < 2.8; x += 0.13) {
    EXPECT_NEAR(s.evaluate(x, 0)[0], std::sin(2 * x), 1e-4);
    EXPECT_NEAR(s.evaluate(x, 1)[0], 2 * std::cos(2 * x), 2e-3);
    EXPECT_NEAR(s.evaluate(x, 2)[0], -4 * std::sin(2 * x), 5e-2);
  }
}

TEST(SmoothingSpline, DerivativesMatchFiniteDifferencesOfTheSpline) {
  std::vector<double> t;
  Eigen::MatrixXd y(100, 2);
  for (int i = 0; i < 100; ++i) {
    t.push_back(0.03 * i);
    y(i, 0) = (i % 7) * 0.01;
    y(i, 1) = std::cos(0.1 * i);
  }
  const SmoothingSpline s = SmoothingSpline::fit(t, y, {0.1, 1e-4, 0.0, 1});
  const double h = 1e-5;
  for (double x = 0.1; x < 2.8; x += 0.17) {
    const Eigen::VectorXd fd1 = (s.evaluate(x + h) - s.evaluate(x - h)) / (2 * h);
    const Eigen::VectorXd fd2 = (s.evaluate(x + h, 1) - s.evaluate(x - h, 1)) / (2 * h);
    EXPECT_LT((fd1 - s.evaluate(x, 1)).norm(), 1e-5);
    EXPECT_LT((fd2 - s.evaluate(x, 2)).norm(), 2e-3);  // finite-difference rounding dominates
  }
}

TEST(SmoothingSpline, SecondDerivativeIsContinuousAcrossKnots) {
  std::vector<double> t;
  Eigen::MatrixXd y(50, 1);
  for (int i = 0; i < 50; ++i) {
    t.push_back(0.1 * i);
    y(i, 0) = (i % 2) ? 0.1 : -0.1;
  }
  const SmoothingSpline s = SmoothingSpline::fit(t, y, {0.2, 1e-6, 0.0, 1});
  for (double knot = 0.2; knot < 4.8; knot += 0.2) {
    EXPECT_NEAR(s.evaluate(knot - 1e-9, 2)[0], s.evaluate(knot + 1e-9, 2)[0], 1e-5);
  }
}

TEST(SmoothingSpline, RobustWeightsSmoothAnIsolatedJumpInsteadOfFollowingIt) {
  std::vector<double> t;
  Eigen::MatrixXd y(200, 1);
  for (int i = 0; i < 200; ++i) {
    t.push_back(0.0334 * i);
    y(i, 0) = i == 100 ? 0.11 : 0.0;  // one 11 cm outlier pose
  }
  const SmoothingSpline robust = SmoothingSpline::fit(t, y, {0.1, 2e-5, 0.03, 4});
  EXPECT_LT(std::abs(robust.evaluate(t[100])[0]), 0.03);
  EXPECT_LT(std::abs(robust.evaluate(t[100], 2)[0]), 3.0);  // no 10 m/s^2 spike in the accelerometer
}

}  // namespace
}  // namespace mvp::sim
