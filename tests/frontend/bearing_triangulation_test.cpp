#include "frontend/geometry/bearing_triangulation.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/geometry/so3.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(BearingTriangulation, RecoversPointsInFrontOfEitherCameraIncludingBehindTheOpticalPlane) {
  const SE3 T_a_b(so3::exp(Eigen::Vector3d(0.1, -0.3, 0.2)), Eigen::Vector3d(0.5, 0.1, -0.2));
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1, 2, 5), Eigen::Vector3d(3, 0, -1), Eigen::Vector3d(-2, -1, 0.2)}) {
    const Eigen::Vector3d f_a = p.normalized();
    const Eigen::Vector3d f_b = (T_a_b.inverse() * p).normalized();
    const auto t = triangulateBearings(f_a, f_b, T_a_b, {1.0 * kDeg, 0.1 * kDeg});
    ASSERT_TRUE(t) << p.transpose();
    EXPECT_LT((t->p_a - p).norm(), 1e-9);
    EXPECT_GT(t->parallax_rad, 1.0 * kDeg);
  }
}

TEST(BearingTriangulation, RejectsPointsBehindParallelRaysLowParallaxAndInconsistentRays) {
  const SE3 T_a_b(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0));
  const Eigen::Vector3d p(0.5, 0, 4);
  const Eigen::Vector3d f_a = p.normalized(), f_b = (p - T_a_b.translation()).normalized();
  EXPECT_TRUE(triangulateBearings(f_a, f_b, T_a_b, {}));
  EXPECT_FALSE(triangulateBearings(-f_a, -f_b, T_a_b, {}));  // the rays meet behind both centres
  EXPECT_FALSE(triangulateBearings(f_a, f_a, T_a_b, {}));    // parallel
  const Eigen::Vector3d far(0.5, 0, 400);
  EXPECT_FALSE(triangulateBearings(far.normalized(), (far - T_a_b.translation()).normalized(), T_a_b, {1.0 * kDeg, 0}));
  // Rays that pass 5 cm apart at 4 m (0.7 degrees) fail a 0.1-degree ray-error check.
  const Eigen::Vector3d skew = (p + Eigen::Vector3d(0, 0.05, 0) - T_a_b.translation()).normalized();
  EXPECT_TRUE(triangulateBearings(f_a, skew, T_a_b, {}));
  EXPECT_FALSE(triangulateBearings(f_a, skew, T_a_b, {0.0, 0.1 * kDeg}));
}

}  // namespace
}  // namespace mvp
