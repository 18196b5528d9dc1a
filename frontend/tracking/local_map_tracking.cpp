#include "frontend/tracking/local_map_tracking.hpp"

#include "core/error.hpp"

namespace mvp {
namespace {

struct Candidate {
  std::size_t camera;
  int keypoint;
  MapPointId point;
};

}  // namespace

LocalMapTrackingParams LocalMapTrackingParams::fromConfig(const ConfigNode& node) {
  LocalMapTrackingParams p;
  p.matcher = ProjectionMatcherParams::fromConfig(node.child("matcher", true));
  p.optimizer = PoseOptimizerParams::fromConfig(node.child("optimizer", true));
  p.min_inliers = node.getInRange<int>("min_inliers", p.min_inliers, 3, 100000);
  p.coarse_radius_px = node.getInRange<double>("coarse_radius_px", p.coarse_radius_px, 0.5, 500.0);
  return p;
}

LocalMapTrackingResult trackLocalMap(const Map& map, const std::vector<MapPointId>& local_points,
                                     const std::vector<CameraFeatures>& frame, const Rig& rig, const SE3& predicted,
                                     const LocalMapTrackingParams& params, const std::optional<PosePrior>& prior) {
  if (frame.size() != rig.cameras.size()) {
    throw Error("local map tracking", "", "the frame has " + std::to_string(frame.size()) + " cameras, the rig " +
                                              std::to_string(rig.cameras.size()));
  }
  const std::size_t cameras = rig.cameras.size();
  std::vector<SE3> T_cam_world;
  for (const RigCamera& camera : rig.cameras) T_cam_world.push_back((predicted * camera.T_imu_cam).inverse());

  // Each point goes to its creating camera if it projects there, else to the first other camera it
  // projects into.
  LocalMapTrackingResult result;
  std::vector<std::vector<const MapPoint*>> per_camera(cameras);
  for (const MapPointId id : local_points) {
    const MapPoint& point = map.mapPoint(id);
    const std::size_t home = static_cast<std::size_t>(point.creatingCamera());
    Eigen::Vector2d uv;
    if (home < cameras && projectIntoCamera(rig.cameras[home], T_cam_world[home], point.position, &uv)) {
      per_camera[home].push_back(&point);
      continue;
    }
    for (std::size_t c = 0; c < cameras; ++c) {
      if (c != home && projectIntoCamera(rig.cameras[c], T_cam_world[c], point.position, &uv)) {
        per_camera[c].push_back(&point);
        ++result.searched_in_other_camera;
        break;
      }
    }
  }

  // Coarse search around the prediction, optimization, then the fine search at the optimized pose.
  result.points.resize(cameras);
  SE3 pose = predicted;
  for (const double radius : {params.coarse_radius_px, params.matcher.radius_px}) {
    ProjectionMatcherParams matcher = params.matcher;
    matcher.radius_px = radius;
    std::vector<Candidate> candidates;
    std::vector<PoseObservation> observations;
    for (std::size_t c = 0; c < cameras; ++c) {
      for (const ProjectionMatch& m : matchByProjection(per_camera[c], frame[c], rig.cameras[c], pose, matcher)) {
        const MapPoint& point = *per_camera[c][m.point];
        const cv::KeyPoint& kp = frame[c].keypoints[static_cast<std::size_t>(m.keypoint)];
        candidates.push_back({c, m.keypoint, point.id});
        observations.push_back({static_cast<int>(c), Eigen::Vector2d(kp.pt.x, kp.pt.y), kp.octave, point.position});
      }
    }
    result.matches = candidates.size();
    for (std::size_t c = 0; c < cameras; ++c) result.points[c].assign(frame[c].size(), std::nullopt);
    result.inliers = 0;
    if (static_cast<int>(candidates.size()) < params.min_inliers) break;
    const PoseOptimizationResult optimized = optimizePose(rig, pose, observations, frame.front().pyramid, params.optimizer, prior);
    pose = optimized.T_world_imu;
    result.inliers = optimized.inlier_count;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (optimized.inliers[i]) {
        result.points[candidates[i].camera][static_cast<std::size_t>(candidates[i].keypoint)] = candidates[i].point;
      }
    }
  }
  result.T_world_imu = pose;
  result.tracked = static_cast<int>(result.inliers) >= params.min_inliers;
  return result;
}

}  // namespace mvp
