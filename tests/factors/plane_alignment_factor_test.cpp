#include "factors/plane_alignment_factor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(PlaneAlignmentFactor, ZeroWhenAlignedAndCorrectJacobians) {
  Values values;
  values.insertVerticalPlane(W(0), VerticalPlane{0.4, 2.0});
  values.insertVerticalPlane(F(0), VerticalPlane{0.4, 2.0});
  const PlaneAlignmentFactor factor(W(0), F(0), 1e-3, 1e-2);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 1e-12);
  values.insertVerticalPlane(W(1), VerticalPlane{0.45, 2.3});
  const PlaneAlignmentFactor off(W(1), F(0), 1e-3, 1e-2);
  const Eigen::VectorXd r = test::evaluateFactor(off, values);
  EXPECT_NEAR(r[0], 0.05 / 1e-3, 1e-6);
  EXPECT_NEAR(r[1], 0.3 / 1e-2, 1e-6);
  EXPECT_CORRECT_FACTOR_JACOBIANS(off, values, 1e-6);
}

TEST(PlaneAlignmentFactor, AzimuthIsComparedOnTheCircle) {
  Values values;
  values.insertVerticalPlane(W(0), VerticalPlane{std::numbers::pi - 0.01, 1.0});
  values.insertVerticalPlane(F(0), VerticalPlane{-std::numbers::pi + 0.01, 1.0});
  const PlaneAlignmentFactor factor(W(0), F(0), 1.0, 1.0);
  EXPECT_NEAR(test::evaluateFactor(factor, values)[0], -0.02, 1e-12);
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-6);
}

// Far from the origin the two residuals part: a plane turned about the wall's centre 30 m away keeps
// its offset there (only the angle residual) though its d at the origin moved 0.5 m, and a plane
// moved along its normal changes the offset alone.
TEST(PlaneAlignmentFactor, TheOffsetIsTakenAtTheReferencePoint) {
  const Eigen::Vector2d centre(3.0, 30.0);
  const double az = 0.1, turn = 0.0175;
  const VerticalPlane face = VerticalPlane::throughPoint(Eigen::Vector3d(std::cos(az), std::sin(az), 0.0), Eigen::Vector3d(3.0, 30.0, 0.0));
  const VerticalPlane turned = VerticalPlane::throughPoint(Eigen::Vector3d(std::cos(az + turn), std::sin(az + turn), 0.0),
                                                           Eigen::Vector3d(3.0, 30.0, 0.0));
  ASSERT_GT(std::abs(turned.distance - face.distance), 0.5);
  Values values;
  values.insertVerticalPlane(W(0), turned);
  values.insertVerticalPlane(F(0), face);
  values.insertVerticalPlane(W(1), VerticalPlane{face.azimuth, face.distance + 0.2});
  const PlaneAlignmentFactor at_wall(W(0), F(0), 1e-2, 1e-2, centre);
  const Eigen::VectorXd r = test::evaluateFactor(at_wall, values);
  EXPECT_NEAR(r[0], turn / 1e-2, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  EXPECT_CORRECT_FACTOR_JACOBIANS(at_wall, values, 1e-6);
  const PlaneAlignmentFactor moved(W(1), F(0), 1e-2, 1e-2, centre);
  EXPECT_NEAR(test::evaluateFactor(moved, values)[1], 0.2 / 1e-2, 1e-9);
  EXPECT_CORRECT_FACTOR_JACOBIANS(moved, values, 1e-6);
  // At the origin (the default) the turn shows as the distance mismatch it makes there.
  const PlaneAlignmentFactor at_origin(W(0), F(0), 1e-2, 1e-2);
  EXPECT_NEAR(test::evaluateFactor(at_origin, values)[1], (turned.distance - face.distance) / 1e-2, 1e-9);
}

TEST(PlaneAlignmentFactor, FromYamlWithDefaultsAndBadSigma) {
  const Config good = Config::fromString("type: plane_alignment\nkeys: [W0, F3]\n", "g.yaml");
  EXPECT_EQ(createFactor(good.root())->type(), "plane_alignment");
  const Config bad = Config::fromString("type: plane_alignment\nkeys: [W0, F3]\nparams: {sigma_angle: -1}\n", "g.yaml");
  EXPECT_THROW(createFactor(bad.root()), Error);
  const Config at = Config::fromString("type: plane_alignment\nkeys: [W0, F3]\nparams: {at_x: 3, at_y: 30}\n", "g.yaml");
  EXPECT_EQ(createFactor(at.root())->type(), "plane_alignment");
  const Config one_key = Config::fromString("type: plane_alignment\nkeys: [W0]\n", "g.yaml");
  EXPECT_THROW(createFactor(one_key.root()), Error);
}

}  // namespace
}  // namespace mvp
