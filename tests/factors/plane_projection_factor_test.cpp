#include "factors/plane_projection_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/geometry/pose4dof.hpp"
#include "core/config/config.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

// A wall at azimuth 2.5 rad (facing near -x, so its azimuth is near the +-pi cut as well), 3 m from the
// origin, seen from a tilted body pose.
struct WallScene {
  VerticalPlane wall{2.9, -3.0};
  SE3 body = test::bodyStateAt(2.0).T_world_body;
  Eigen::Vector3d normal_body = body.rotation().transpose() * wall.normal();
  double distance_body = wall.distance - wall.normal().dot(body.translation());
};

TEST(PlaneProjectionFactor, ZeroAtGroundTruthAndCorrectJacobians) {
  const WallScene s;
  for (bool four_dof : {false, true}) {
    Values values;
    values.insertPose(X(0), s.body, four_dof);
    values.insertVerticalPlane(W(0), s.wall);
    const PlaneProjectionFactor factor(X(0), W(0), s.normal_body, s.distance_body, 0.01, 0.02);
    EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-9);
    values.setPose(X(0), SE3(rotationFromYaw(0.05), Eigen::Vector3d(0.1, -0.2, 0.0)) * s.body);
    EXPECT_GT(test::evaluateFactor(factor, values).norm(), 1.0);
    EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-6);
  }
}

TEST(PlaneProjectionFactor, MovingAlongTheWallChangesNothing) {
  const WallScene s;
  Values values;
  const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(s.wall.normal());
  values.insertPose(X(0), SE3(s.body.quaternion(), s.body.translation() + 0.7 * along + Eigen::Vector3d(0, 0, 0.4)));
  values.insertVerticalPlane(W(0), s.wall);
  const PlaneProjectionFactor factor(X(0), W(0), s.normal_body, s.distance_body, 0.01, 0.02);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-9);
}

TEST(PlaneProjectionFactor, FromYamlAndNanIsAnError) {
  const Config good = Config::fromString(
      "type: plane_projection\nkeys: [X1, W2]\nparams: {normal: [1, 0, 0], distance: 2.5, sigma_angle: 0.01}\n", "g.yaml");
  EXPECT_EQ(createFactor(good.root())->keys()[1], W(2));
  const Config nan = Config::fromString(
      "type: plane_projection\nkeys: [X1, W2]\nparams: {normal: [1, 0, 0], distance: .nan}\n", "g.yaml");
  EXPECT_THROW(createFactor(nan.root()), Error);
  EXPECT_THROW(PlaneProjectionFactor(X(0), W(0), Eigen::Vector3d::Zero(), 1.0, 0.01, 0.01), Error);
}

}  // namespace
}  // namespace mvp
