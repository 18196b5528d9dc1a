#pragma once
// Which body the estimated trajectory describes. Our runs and the Hilti ground truth give cam0; other
// systems (OpenVINS's poseimu) give the IMU, which the rig's cam0 extrinsics turn into cam0.
#include <string>
#include <vector>

#include "core/geometry/se3.hpp"
#include "core/io/tum.hpp"

namespace mvp::eval {

enum class EstimateFrame { kCam0, kImu };

// "cam0" or "imu"; throws mvp::Error(option_name, "", ...) otherwise.
EstimateFrame parseEstimateFrame(const std::string& text, const std::string& option_name = "--est-frame");
std::string estimateFrameName(EstimateFrame frame);

// T_world_cam0 = T_world_imu * T_imu_cam0, restamped from the IMU clock to cam0's: t_cam = t_imu - shift
// (Kalibr's timeshift_cam_imu: t_imu = t_cam + shift), since the reference is stamped by camera frames.
std::vector<StampedPose> imuToCam0(const std::vector<StampedPose>& imu_poses, const SE3& T_imu_cam0,
                                   double cam0_time_shift_s);

}  // namespace mvp::eval
