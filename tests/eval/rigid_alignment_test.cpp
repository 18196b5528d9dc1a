#include "eval/rigid_alignment.hpp"

#include <gtest/gtest.h>

#include "core/geometry/so3.hpp"

namespace mvp::eval {
namespace {

std::vector<Eigen::Vector3d> cloud() {
  return {{0, 0, 0}, {4, 0, 0.5}, {4, 3, 1}, {0, 3, 0.2}, {2, 1, 2}, {1, 2, -1}};
}

TEST(RigidAlignment, RecoversAKnownTransform) {
  const SE3 T(so3::exp(Eigen::Vector3d(0.3, -0.2, 2.5)), Eigen::Vector3d(10, -4, 2));
  std::vector<Eigen::Vector3d> target;
  for (const auto& p : cloud()) target.push_back(T * p);
  const auto found = alignRigid(cloud(), target);
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(found->matrix().isApprox(T.matrix(), 1e-9));
}

TEST(RigidAlignment, NeverReflectsOrScales) {
  // A mirrored target: the best proper rotation, not the reflection that would fit exactly.
  std::vector<Eigen::Vector3d> target;
  for (const auto& p : cloud()) target.push_back(Eigen::Vector3d(-2.0 * p.x(), 2.0 * p.y(), 2.0 * p.z()));
  const auto found = alignRigid(cloud(), target);
  ASSERT_TRUE(found.has_value());
  EXPECT_NEAR(found->rotation().determinant(), 1.0, 1e-12);
}

TEST(RigidAlignment, RejectsTooFewOrCollinearPoints) {
  EXPECT_FALSE(alignRigid({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}).has_value());
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}};
  EXPECT_FALSE(alignRigid(line, line).has_value());
  EXPECT_FALSE(alignRigid(cloud(), {{0, 0, 0}}).has_value());
}

}  // namespace
}  // namespace mvp::eval
