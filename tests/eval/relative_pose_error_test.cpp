#include "eval/relative_pose_error.hpp"

#include <gtest/gtest.h>

#include "core/geometry/so3.hpp"

namespace mvp::eval {
namespace {

std::vector<SE3> straightLine(double scale) {
  std::vector<SE3> poses;
  for (int i = 0; i <= 30; ++i) poses.push_back(SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(scale * i, 0, 0)));
  return poses;
}

TEST(RelativePoseError, ZeroForTheSameTrajectoryInAnotherFrame) {
  const SE3 T(so3::exp(Eigen::Vector3d(0, 0, 1.0)), Eigen::Vector3d(5, 5, 0));
  std::vector<SE3> moved;
  for (const SE3& p : straightLine(1.0)) moved.push_back(T * p);
  const RelativePoseError rpe = relativePoseError(straightLine(1.0), moved, 10.0);
  EXPECT_EQ(rpe.translation_m.count, 21u);  // poses 0..20 have a partner 10 m ahead
  EXPECT_NEAR(rpe.translation_m.rmse, 0.0, 1e-9);
  EXPECT_NEAR(rpe.rotation_deg.rmse, 0.0, 1e-6);
}

TEST(RelativePoseError, ScaleDriftOfOnePercentGivesTenCentimetresPerTenMetres) {
  const RelativePoseError rpe = relativePoseError(straightLine(1.0), straightLine(1.01), 10.0);
  EXPECT_NEAR(rpe.translation_m.rmse, 0.1, 1e-9);
  EXPECT_NEAR(rpe.translation_m.max, 0.1, 1e-9);
}

TEST(RelativePoseError, NoPairsOnAShortRun) {
  EXPECT_EQ(relativePoseError(straightLine(0.1), straightLine(0.1), 10.0).translation_m.count, 0u);
}

}  // namespace
}  // namespace mvp::eval
