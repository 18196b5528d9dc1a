#include "factors/imu_gravity_scale_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/geometry/so3.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

// A visual map at scale 1/2.5 in a frame turned away from gravity: the factor must be zero at the true
// scale and gravity direction of that frame.
TEST(ImuGravityScaleFactor, ZeroAtTrueScaleAndGravityAndCorrectJacobians) {
  const double scale = 2.5;
  const Eigen::Matrix3d R_visual_world = so3::exp(Eigen::Vector3d(0.3, -0.2, 0.7));
  const test::BodyState a = test::bodyStateAt(1.0), b = test::bodyStateAt(1.2);
  auto visual = [&](const test::BodyState& s) {
    return SE3(R_visual_world * s.T_world_body.rotation(), R_visual_world * s.T_world_body.translation() / scale);
  };
  auto pre = std::make_shared<ImuPreintegrator>(PreintegrationParams::fromNoise(test::backToBackRig().imu), ImuBias());
  pre->integrateSamples(test::imuSamples(1.0, 1.2, 1000.0, ImuBias()), 1.0, 1.2);
  const ImuGravityScaleFactor factor({X(0), V(0), X(1), V(1), B(0), G(0), S(0)}, pre);
  Values values;
  values.insertPose(X(0), visual(a));
  values.insertVelocity(V(0), R_visual_world * a.velocity);
  values.insertPose(X(1), visual(b));
  values.insertVelocity(V(1), R_visual_world * b.velocity);
  values.insertBias(B(0), ImuBias());
  values.insertGravityDirection(G(0), R_visual_world * Eigen::Vector3d(0, 0, -1));
  values.insertScale(S(0), scale);
  EXPECT_LT(test::evaluateFactor(factor, values).norm(), 0.1);  // 1 kHz discretization
  values.setVelocity(V(0), values.velocity(V(0)) + Eigen::Vector3d(0.05, 0.0, 0.02));
  double* s = values.data(S(0));
  s[0] = 2.0;
  EXPECT_GT(test::evaluateFactor(factor, values).norm(), 1.0);
  EXPECT_CORRECT_FACTOR_JACOBIANS(factor, values, 1e-5);
}

}  // namespace
}  // namespace mvp
