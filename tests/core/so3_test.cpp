#include "core/geometry/so3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace mvp {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Eigen::Vector3d> unitAxes() {
  return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
          Eigen::Vector3d(1, 2, 3).normalized(), Eigen::Vector3d(-0.3, 0.9, -0.1).normalized()};
}

// Angles that exercise the series branches, their threshold and the neighbourhood of pi.
std::vector<double> testAngles() {
  return {0.0, 1e-12, 1e-8, 1e-5, 0.999e-3, 1.001e-3, 0.1, 1.0, 2.5, kPi - 1e-3, kPi - 1e-6, kPi - 1e-9};
}

// Central-difference Jacobian of the tangent error as a function of w.
template <typename ErrorOfDelta>
Eigen::Matrix3d numericalJacobian(ErrorOfDelta error) {
  const double h = 1e-6;
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(i);
    J.col(i) = (error(d) - error(-d)) / (2.0 * h);
  }
  return J;
}

TEST(So3, HatVeeRoundTripAndCrossProduct) {
  const Eigen::Vector3d w(0.3, -1.2, 2.0);
  const Eigen::Vector3d v(-0.7, 0.1, 0.4);
  EXPECT_TRUE(so3::vee(so3::hat(w)).isApprox(w));
  EXPECT_TRUE((so3::hat(w) * v).isApprox(w.cross(v)));
}

TEST(So3, ExpOfLogIsIdentityMapIncludingNearZeroAndPi) {
  for (const Eigen::Vector3d& axis : unitAxes()) {
    for (double angle : testAngles()) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      EXPECT_LT((so3::exp(so3::log(R)) - R).norm(), 1e-12) << "angle " << angle;
    }
  }
}

TEST(So3, LogOfExpReturnsTheRotationVector) {
  for (const Eigen::Vector3d& axis : unitAxes()) {
    for (double angle : testAngles()) {
      const Eigen::Vector3d w = angle * axis;
      EXPECT_LT((so3::log(so3::exp(w)) - w).norm(), 1e-12) << "angle " << angle;
      EXPECT_LT((so3::log(so3::expQuaternion(w)) - w).norm(), 1e-12) << "angle " << angle;
    }
  }
}

TEST(So3, LogAtExactlyPiGivesAngleOfPi) {
  for (const Eigen::Vector3d& axis : unitAxes()) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(kPi, axis).toRotationMatrix();
    const Eigen::Vector3d w = so3::log(R);
    EXPECT_NEAR(w.norm(), kPi, 1e-12);
    // Either sign of the axis is the same rotation.
    EXPECT_NEAR(std::abs(w.normalized().dot(axis)), 1.0, 1e-12);
  }
}

TEST(So3, AngleBeyondPiWrapsIntoZeroToPi) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d w = so3::log(so3::exp((kPi + 0.5) * axis));
  EXPECT_LT((w - (-(kPi - 0.5)) * axis).norm(), 1e-12);
}

TEST(So3, ExpMatchesEigenAngleAxis) {
  const Eigen::Vector3d w(0.4, -0.2, 1.1);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  EXPECT_LT((so3::exp(w) - expected).norm(), 1e-14);
  EXPECT_LT((so3::expQuaternion(w).toRotationMatrix() - expected).norm(), 1e-14);
}

TEST(So3, LogReorthonormalizesItsInput) {
  const Eigen::Vector3d w(0.2, 0.5, -0.3);
  Eigen::Matrix3d noisy = so3::exp(w);
  noisy(0, 1) += 1e-7;
  EXPECT_LT((so3::log(noisy) - w).norm(), 1e-6);
}

TEST(So3, RightJacobianMatchesNumericalDifferentiation) {
  for (const Eigen::Vector3d& axis : unitAxes()) {
    for (double angle : {0.0, 1e-4, 0.3, 1.5, 3.0}) {
      const Eigen::Vector3d w = angle * axis;
      const Eigen::Matrix3d R_inv = so3::exp(w).transpose();
      const Eigen::Matrix3d J = numericalJacobian(
          [&](const Eigen::Vector3d& d) { return so3::log(R_inv * so3::exp(w + d)); });
      EXPECT_LT((so3::rightJacobian(w) - J).norm(), 1e-8) << "angle " << angle;
    }
  }
}

TEST(So3, LeftJacobianMatchesNumericalDifferentiation) {
  for (const Eigen::Vector3d& axis : unitAxes()) {
    for (double angle : {0.0, 1e-4, 0.3, 1.5, 3.0}) {
      const Eigen::Vector3d w = angle * axis;
      const Eigen::Matrix3d R_inv = so3::exp(w).transpose();
      const Eigen::Matrix3d J = numericalJacobian(
          [&](const Eigen::Vector3d& d) { return so3::log(so3::exp(w + d) * R_inv); });
      EXPECT_LT((so3::leftJacobian(w) - J).norm(), 1e-8) << "angle " << angle;
    }
  }
}

TEST(So3, InverseJacobiansMatchNumericalDifferentiationOfLog) {
  // d log(R exp(d)) / d d = Jr^-1(log R), and d log(exp(d) R) / d d = Jl^-1(log R).
  const Eigen::Vector3d w(0.6, -1.1, 0.9);
  const Eigen::Matrix3d R = so3::exp(w);
  const Eigen::Matrix3d Jr_inv = numericalJacobian([&](const Eigen::Vector3d& d) { return so3::log(R * so3::exp(d)); });
  const Eigen::Matrix3d Jl_inv = numericalJacobian([&](const Eigen::Vector3d& d) { return so3::log(so3::exp(d) * R); });
  EXPECT_LT((so3::rightJacobianInverse(w) - Jr_inv).norm(), 1e-8);
  EXPECT_LT((so3::leftJacobianInverse(w) - Jl_inv).norm(), 1e-8);
}

TEST(So3, JacobianTimesItsInverseIsIdentity) {
  for (const Eigen::Vector3d& axis : unitAxes()) {
    for (double angle : testAngles()) {
      const Eigen::Vector3d w = angle * axis;
      if (angle > 3.0) continue;  // the inverses are singular at 2 pi and ill-conditioned near it
      EXPECT_LT((so3::rightJacobian(w) * so3::rightJacobianInverse(w) - Eigen::Matrix3d::Identity()).norm(), 1e-12)
          << "angle " << angle;
      EXPECT_LT((so3::leftJacobian(w) * so3::leftJacobianInverse(w) - Eigen::Matrix3d::Identity()).norm(), 1e-12)
          << "angle " << angle;
    }
  }
}

TEST(So3, JacobiansAreContinuousAcrossTheSeriesThreshold) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  // The two points differ by 2e-15 rad, so any visible jump would come from the branch switch.
  const Eigen::Vector3d below = (1e-3 - 1e-15) * axis;
  const Eigen::Vector3d above = (1e-3 + 1e-15) * axis;
  EXPECT_LT((so3::rightJacobian(below) - so3::rightJacobian(above)).norm(), 1e-12);
  EXPECT_LT((so3::rightJacobianInverse(below) - so3::rightJacobianInverse(above)).norm(), 1e-12);
}

TEST(So3, OrthonormalizeReturnsNearestRotation) {
  Eigen::Matrix3d M = so3::exp(Eigen::Vector3d(0.3, 0.2, -0.8));
  M += 1e-3 * Eigen::Matrix3d::Random();
  const Eigen::Matrix3d R = so3::orthonormalize(M);
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  EXPECT_LT((R - M).norm(), 1e-2);
}

TEST(So3, OrthonormalizeNeverReturnsAReflection) {
  const Eigen::Matrix3d reflection = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_NEAR(so3::orthonormalize(reflection).determinant(), 1.0, 1e-14);
}

}  // namespace
}  // namespace mvp
