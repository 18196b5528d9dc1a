#include "eval/estimate_frame.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"

namespace mvp::eval {
namespace {

TEST(EstimateFrame, ParsesTheTwoNames) {
  EXPECT_EQ(parseEstimateFrame("cam0"), EstimateFrame::kCam0);
  EXPECT_EQ(parseEstimateFrame("imu"), EstimateFrame::kImu);
  EXPECT_THROW(parseEstimateFrame("cam1"), Error);
  EXPECT_EQ(estimateFrameName(EstimateFrame::kImu), "imu");
}

TEST(EstimateFrame, ImuPosesBecomeCam0PosesOnTheCameraClock) {
  const SE3 T_world_imu(so3::exp(Eigen::Vector3d(0.1, 0.2, 1.0)), Eigen::Vector3d(1, 2, 3));
  const SE3 T_imu_cam0(so3::exp(Eigen::Vector3d(M_PI / 2, 0, 0)), Eigen::Vector3d(-0.015, -0.012, 0.02));
  const auto cam0 = imuToCam0({{100.0, T_world_imu}}, T_imu_cam0, -0.0066);
  ASSERT_EQ(cam0.size(), 1u);
  EXPECT_DOUBLE_EQ(cam0[0].t, 100.0066);  // t_cam = t_imu - shift
  // The camera centre is the IMU pose applied to the camera's position in the IMU frame.
  EXPECT_TRUE(cam0[0].pose.translation().isApprox(T_world_imu * T_imu_cam0.translation(), 1e-12));
  EXPECT_TRUE(cam0[0].pose.matrix().isApprox((T_world_imu * T_imu_cam0).matrix(), 1e-12));
}

}  // namespace
}  // namespace mvp::eval
