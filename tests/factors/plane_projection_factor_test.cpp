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

// A wall 30 m from the origin, turned by 5 mrad about the point its observer saw: at the wall it still
// meets the observation, at the origin it is 0.1 m (5 sigmas) off it. Moved 0.1 m across at the wall with
// the same turn, it meets the observation at the origin, and the reference point shows the 0.1 m.
TEST(PlaneProjectionFactor, TheOffsetIsTakenAtTheReferencePoint) {
  const VerticalPlane wall{M_PI / 2, 30.0};  // y = 30, facing +y
  const SE3 body(Eigen::Matrix3d::Identity(), Eigen::Vector3d(20.0, 32.0, 1.3));
  const Eigen::Vector3d normal_body = wall.normal();
  const double distance_body = wall.distance - wall.normal().dot(body.translation());
  const Eigen::Vector2d at(20.0, 30.0);
  const auto residual = [&](const VerticalPlane& w, const Eigen::Vector2d& reference) {
    Values values;
    values.insertPose(X(0), body, true);
    values.insertVerticalPlane(W(0), w);
    return test::evaluateFactor(PlaneProjectionFactor(X(0), W(0), normal_body, distance_body, 0.01, 0.02, reference), values);
  };
  // The wall turned by 5 mrad about (20, 30): its distance from the origin changes by 0.1 m.
  const VerticalPlane turned = VerticalPlane::throughPoint(Eigen::Vector3d(-std::sin(0.005), std::cos(0.005), 0.0),
                                                           Eigen::Vector3d(20.0, 30.0, 0.0));
  EXPECT_NEAR(residual(turned, at)[1], 0.0, 1e-9);
  EXPECT_NEAR(std::abs(residual(turned, Eigen::Vector2d::Zero())[1]), 5.0, 0.05);
  // The wall 0.1 m farther across at (20, 30), turned so that its distance from the origin is unchanged.
  const VerticalPlane shifted = VerticalPlane::throughPoint(turned.normal(), Eigen::Vector3d(20.0, 30.1, 0.0));
  EXPECT_NEAR(residual(shifted, Eigen::Vector2d::Zero())[1], 0.0, 0.05);
  EXPECT_NEAR(std::abs(residual(shifted, at)[1]), 5.0, 0.01);
  Values values;
  values.insertPose(X(0), SE3(rotationFromYaw(0.02), Eigen::Vector3d(0.1, -0.2, 0.0)) * body, true);
  values.insertVerticalPlane(W(0), shifted);
  EXPECT_CORRECT_FACTOR_JACOBIANS(PlaneProjectionFactor(X(0), W(0), normal_body, distance_body, 0.01, 0.02, at), values, 1e-6);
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
