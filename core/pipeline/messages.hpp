#pragma once
// The message types of the built-in topics.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>

#include "core/geometry/se3.hpp"
#include "core/imu.hpp"
#include "core/pipeline/message.hpp"

namespace mvp {

// Topic "imu": one IMU sample (t = IMU clock).
struct ImuMessage : Message {
  ImuSample sample;
};

// Topic "image": one camera image (t = the image's own stamp, camera clock; the IMU-clock time is
// t + rig camera time shift). `image` is empty when the source was told not to decode pixels.
struct ImageMessage : Message {
  int camera = 0;
  std::int64_t t_ns = 0;
  std::size_t index = 0;  // position in that camera's stream
  cv::Mat image;
};

// Topic "pose": the body (IMU) pose in the world/plan frame at an image's stamp (t = camera clock).
struct PoseMessage : Message {
  SE3 T_world_body;
  Eigen::Vector3d velocity_world = Eigen::Vector3d::Zero();
};

}  // namespace mvp
