#include "backend/relative_edge_sigmas.hpp"

#include <gtest/gtest.h>

#include "core/geometry/pose4dof.hpp"

namespace mvp {
namespace {

TEST(RelativeEdgeSigmas, KeyframesAtRestAreHeldTightlyAndMotionLoosensTheEdge) {
  const RelativeEdgeSigmas sigmas;
  const SE3 a(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1.0, 2.0, 1.3));
  const auto [rest_yaw, rest_translation] = sigmas.between(a, a);
  EXPECT_DOUBLE_EQ(rest_yaw, sigmas.yaw_rad);
  EXPECT_DOUBLE_EQ(rest_translation, sigmas.translation_m);

  const SE3 walked(Eigen::Matrix3d::Identity(), a.translation() + Eigen::Vector3d(2.0, 0.0, 0.0));
  const auto [walk_yaw, walk_translation] = sigmas.between(a, walked);
  EXPECT_DOUBLE_EQ(walk_translation, sigmas.translation_m + 2.0 * sigmas.translation_per_m);
  EXPECT_DOUBLE_EQ(walk_yaw, sigmas.yaw_rad + 2.0 * sigmas.yaw_per_m);

  const SE3 turned(rotationFromYaw(-0.5), a.translation());
  EXPECT_NEAR(sigmas.between(a, turned).first, sigmas.yaw_rad + 0.5 * sigmas.yaw_per_rad, 1e-12);

  // Over a merge seam the edge is as loose as dead reckoning over the lost interval.
  EXPECT_EQ(sigmas.between(a, a, /*over_seam=*/true), std::make_pair(sigmas.seam_yaw_rad, sigmas.seam_translation_m));
}

}  // namespace
}  // namespace mvp
