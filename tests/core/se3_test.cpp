#include "core/geometry/se3.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/geometry/so3.hpp"

namespace mvp {
namespace {

Vector6d tangent(double p0, double p1, double p2, double r0, double r1, double r2) {
  Vector6d xi;
  xi << p0, p1, p2, r0, r1, r2;
  return xi;
}

Eigen::Matrix4d hat4(const Vector6d& xi) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
  X.topLeftCorner<3, 3>() = so3::hat(xi.head<3>());
  X.topRightCorner<3, 1>() = xi.tail<3>();
  return X;
}

TEST(Se3, DefaultIsIdentity) {
  EXPECT_TRUE(SE3().matrix().isIdentity());
  EXPECT_TRUE(SE3::identity().log().isZero());
}

TEST(Se3, ExpLogRoundTrip) {
  const double near_pi = std::numbers::pi - 1e-7;
  for (const Vector6d& xi : {tangent(0, 0, 0, 1, -2, 3), tangent(1e-9, -2e-9, 1e-9, 0.5, 0.1, -0.2),
                             tangent(0.3, -0.4, 1.2, -1, 2, 0.5), tangent(0, 0, near_pi, 2, -1, 0.3)}) {
    EXPECT_LT((SE3::exp(xi).log() - xi).norm(), 1e-9) << xi.transpose();
  }
}

TEST(Se3, ExpOfSmallTangentIsFirstOrderInHat) {
  const Vector6d xi = 1e-7 * tangent(1, -2, 0.5, 3, 1, -1);
  const Eigen::Matrix4d expected = Eigen::Matrix4d::Identity() + hat4(xi);
  EXPECT_LT((SE3::exp(xi).matrix() - expected).norm(), 1e-13);
}

TEST(Se3, ExpMatchesMatrixExponentialSeries) {
  const Vector6d xi = tangent(0.4, -0.3, 0.9, 1.5, -0.5, 2.0);
  // Truncated power series of the 4x4 generator, converged far below the tolerance.
  Eigen::Matrix4d term = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d sum = term;
  for (int k = 1; k < 30; ++k) {
    term = term * hat4(xi) / k;
    sum += term;
  }
  EXPECT_LT((SE3::exp(xi).matrix() - sum).norm(), 1e-12);
}

TEST(Se3, AdjointMovesPerturbationsAcrossTheTransform) {
  const SE3 T = SE3::exp(tangent(0.2, 1.0, -0.7, 3, -1, 2));
  const Vector6d xi = tangent(-0.3, 0.1, 0.5, 0.4, 1.1, -0.6);
  const SE3 lhs = T * SE3::exp(xi) * T.inverse();
  const SE3 rhs = SE3::exp(T.adjoint() * xi);
  EXPECT_LT((lhs.matrix() - rhs.matrix()).norm(), 1e-12);
}

TEST(Se3, ComposeAndInverse) {
  const SE3 A = SE3::exp(tangent(0.1, -0.2, 0.3, 1, 2, 3));
  const SE3 B = SE3::exp(tangent(-0.5, 0.4, 0.2, -2, 0.5, 1));
  const Eigen::Vector3d p(0.7, -1.3, 2.2);
  EXPECT_LT(((A * B) * p - A * (B * p)).norm(), 1e-12);
  EXPECT_LT(((A * B).matrix() - A.matrix() * B.matrix()).norm(), 1e-12);
  EXPECT_LT((A * A.inverse()).log().norm(), 1e-12);
  EXPECT_LT((A.inverse().matrix() - A.matrix().inverse()).norm(), 1e-12);
  EXPECT_LT((A.inverse() * (A * p) - p).norm(), 1e-12);
}

TEST(Se3, RotationAndTranslationConstructorsAgree) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 0, 1).normalized()));
  const Eigen::Vector3d t(1, 2, 3);
  EXPECT_LT((SE3(q, t).matrix() - SE3(q.toRotationMatrix(), t).matrix()).norm(), 1e-14);
}

TEST(Se3, FromMatrixKeepsTranslationAndReorthonormalizesRotation) {
  Eigen::Matrix4d M = SE3(so3::exp(Eigen::Vector3d(0.3, 0.2, -0.1)), Eigen::Vector3d(4, 5, 6)).matrix();
  M(0, 1) += 1e-6;  // as if read with few digits from a calibration file
  const SE3 T = SE3::fromMatrix(M);
  const Eigen::Matrix3d R = T.rotation();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_LT((R - M.topLeftCorner<3, 3>()).norm(), 1e-6);
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(4, 5, 6)));
}

TEST(Se3, RightPerturbationConvention) {
  // T * exp(xi) with a pure translation tangent moves along T's own axes.
  const SE3 T(Eigen::Matrix3d(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ())),
              Eigen::Vector3d(1, 0, 0));
  const SE3 moved = T * SE3::exp(tangent(0, 0, 0, 1, 0, 0));
  EXPECT_LT((moved.translation() - Eigen::Vector3d(1, 1, 0)).norm(), 1e-12);
}

}  // namespace
}  // namespace mvp
