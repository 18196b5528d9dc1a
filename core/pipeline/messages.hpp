#pragma once
// The message types of the built-in topics.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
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
  Eigen::Vector3d normal_w = Eigen::Vector3d::UnitX();  // the point's mean viewing direction (cameras to point)
};

struct MapViewPoint {
  std::uint64_t point = 0;
  Eigen::Vector3d position_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_w = Eigen::Vector3d::Zero();  // the point's mean viewing direction (cameras to point)
};

// Topic "map_view": what one tracked frame did to the SLAM's map (t = IMU clock), for modules that follow
// the map without owning it (the wall module, the plan integration): the points it matched, and, when the
// frame became a keyframe, the local map's points and every keyframe's pose after local mapping. Positions
// and poses are in the SLAM world frame of map `map` at that moment (gravity-aligned once `inertial`);
// `T_plan_world` is the 4-DoF anchor to the plan (init_pose.tum), once the SLAM has fixed it for this map.
struct MapViewMessage : Message {
  std::uint64_t map = 0;
  bool inertial = false;
  bool scale_settled = false;  // the SLAM will not rescale this map any more (its IMU refinements are done)
  SE3 T_world_imu;
  std::vector<std::int64_t> stamps_ns;  // per rig camera, its image's stamp (camera clock); -1 when missing
  std::vector<MapViewObservation> observations;
  // Map points fused since the previous view, (merged away, kept), in the order fused: followers keyed
  // by point id carry what they know of the first over to the second.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> merged_points;
  std::optional<std::uint64_t> keyframe;
  SE3 T_world_keyframe;  // the keyframe's pose after local mapping
  std::vector<MapViewPoint> local_points;
  std::vector<std::pair<std::uint64_t, SE3>> keyframe_poses;  // every keyframe of the map, id order
  std::vector<std::uint64_t> covisible;  // keyframes sharing map points with the new one
  std::optional<SE3> T_plan_world;
  // plan_correction messages the SLAM had received when it made this view: a follower that sent more
  // knows the view predates the rest.
  std::size_t plan_corrections_received = 0;
  // Loop corrections the SLAM had written back when it made this view: one more moved keyframes all
  // over the map, and a follower that placed things by keyframe poses moves them with the keyframes.
  std::size_t loops_closed = 0;
  // Lengths of this map's frame against the frame the IMU initialized it in: each IMU rescaling of the
  // map (about its origin) multiplied it by its scale. A follower that keeps geometry measured in the map
  // (the wall module's walls) scales it by the ratio when it changes.
  double map_scale = 1.0;
};

// The wall as one keyframe measured it, n_b . p_b = d_b in that keyframe's body (IMU) frame.
struct WallMeasurementView {
  std::uint64_t keyframe = 0;
  Eigen::Vector3d normal_body = Eigen::Vector3d::UnitX();
  double distance_body = 0.0;
};

// One confirmed wall W_s in the SLAM world frame of its map: the vertical plane n . p = distance (n
// horizontal, towards the side it was seen from) and its extent on it.
struct ConfirmedWall {
  int id = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  double distance = 0.0;
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero(), p1 = Eigen::Vector2d::Zero();
  std::vector<WallMeasurementView> measurements;
};

// Topic "walls": after a keyframe's fit, the wall module's confirmed walls (t = IMU clock).
struct WallsMessage : Message {
  std::uint64_t map = 0;
  std::uint64_t keyframe = 0;
  std::vector<ConfirmedWall> walls;
};

// Topic "wall_matches": a committed association, the plan face a detected wall was matched to (plan frame).
struct WallMatchMessage : Message {
  int wall = 0;
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero(), p1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();
  std::string wall_class;
};

// A keyframe's corrected target and the normals of the plan walls behind it (SLAM world frame): the
// persistent anisotropic prior of later optimizations.
struct PlanPriorTarget {
  std::uint64_t keyframe = 0;
  SE3 target;
  std::vector<Eigen::Vector3d> normals;
  bool exterior = false;  // from a match to an exterior face (the paper's Step 3 takes only these into loops)
};

// Topic "plan_correction": the plan integration's write-back (t = IMU clock). Every keyframe from
// `keyframes.front()` on moved from `before` (the pose the integration saw) to `after`; keyframes newer
// than the last listed follow the last one's motion. `priors` re-enter the SLAM's later optimizations.
struct PlanCorrectionMessage : Message {
  struct Moved {
    std::uint64_t keyframe = 0;
    SE3 before, after;
  };
  std::uint64_t map = 0;
  SE3 T_plan_world;  // the anchor the integration put the map on the plan with
  std::vector<Moved> keyframes;
  std::vector<PlanPriorTarget> priors;
};

// Topic "keyframe_poses": once, at the end of the run, the final IMU pose of every keyframe of the SLAM's
// final map, in the frame the trajectory is written in (the plan frame when anchored to init_pose.tum).
struct KeyFramePosesMessage : Message {
  std::uint64_t map = 0;
  std::vector<std::pair<std::uint64_t, SE3>> T_world_imu;
};

}  // namespace mvp
