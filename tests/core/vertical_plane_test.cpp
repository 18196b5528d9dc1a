#include "core/variables/vertical_plane.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(VerticalPlane, ThroughPointAndSignedDistance) {
  const VerticalPlane plane = VerticalPlane::throughPoint(Eigen::Vector3d(0, 2, 0.5), Eigen::Vector3d(1, 3, -1));
  EXPECT_NEAR(plane.azimuth, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(plane.distance, 3.0, 1e-12);
  EXPECT_NEAR(plane.signedDistance(Eigen::Vector3d(7, 4, 2)), 1.0, 1e-12);
  EXPECT_THROW(VerticalPlane::throughPoint(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero()), Error);
}

TEST(VerticalPlaneManifold, KeepsTheInvariantsAcrossTheAzimuthCut) {
  const VerticalPlaneManifold manifold;
  const Eigen::Vector2d x(std::numbers::pi - 0.1, 2.0), y(-std::numbers::pi + 0.05, -1.0);
  EXPECT_EQ(test::manifoldInvariantFailures(manifold, x, Eigen::Vector2d(0.3, 0.5), y), "");
  double diff[2];
  manifold.Minus(y.data(), x.data(), diff);
  EXPECT_NEAR(diff[0], 0.15, 1e-12);  // the short way round
}

}  // namespace
}  // namespace mvp
