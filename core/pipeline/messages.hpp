#pragma once
// The message types of the built-in topics.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>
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

// One map point matched in a tracked frame, for modules that follow the SLAM's map.
struct MapViewObservation {
  std::uint64_t point = 0;
  int camera = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // the matched keypoint
  Eigen::Vector3d position_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_w = Eigen::Vector3d::UnitX();  // the point's mean viewing direction (point to cameras)
};

struct MapViewPoint {
  std::uint64_t point = 0;
  Eigen::Vector3d position_w = Eigen::Vector3d::Zero();
};

// Topic "map_view": what one tracked frame did to the SLAM's map (t = IMU clock), for modules that follow
// the map without owning it (the wall module): the points it matched, and, when the frame became a
// keyframe, the local map's points after local mapping. Positions and poses are in the SLAM world frame of
// map `map` at that moment (gravity-aligned once `inertial`), not yet anchored to the plan.
struct MapViewMessage : Message {
  std::uint64_t map = 0;
  bool inertial = false;
  SE3 T_world_imu;
  std::vector<std::int64_t> stamps_ns;  // per rig camera, its image's stamp (camera clock); -1 when missing
  std::vector<MapViewObservation> observations;
  std::optional<std::uint64_t> keyframe;
  SE3 T_world_keyframe;  // the keyframe's pose after local mapping
  std::vector<MapViewPoint> local_points;
};

// Topic "keyframe_poses": once, at the end of the run, the final IMU pose of every keyframe of the SLAM's
// final map, in the frame the trajectory is written in (the plan frame when anchored to init_pose.tum).
struct KeyFramePosesMessage : Message {
  std::uint64_t map = 0;
  std::vector<std::pair<std::uint64_t, SE3>> T_world_imu;
};

}  // namespace mvp
