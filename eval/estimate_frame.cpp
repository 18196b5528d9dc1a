#include "eval/estimate_frame.hpp"

#include "core/error.hpp"

namespace mvp::eval {

EstimateFrame parseEstimateFrame(const std::string& text, const std::string& option_name) {
  if (text == "cam0") return EstimateFrame::kCam0;
  if (text == "imu") return EstimateFrame::kImu;
  throw Error(option_name, "", "'" + text + "' is not a frame: use cam0 or imu");
}

std::string estimateFrameName(EstimateFrame frame) { return frame == EstimateFrame::kImu ? "imu" : "cam0"; }

std::vector<StampedPose> imuToCam0(const std::vector<StampedPose>& imu_poses, const SE3& T_imu_cam0,
                                   double cam0_time_shift_s) {
  std::vector<StampedPose> cam0_poses;
  cam0_poses.reserve(imu_poses.size());
  for (const StampedPose& pose : imu_poses) {
    cam0_poses.push_back({pose.t - cam0_time_shift_s, pose.pose * T_imu_cam0});
  }
  return cam0_poses;
}

}  // namespace mvp::eval
