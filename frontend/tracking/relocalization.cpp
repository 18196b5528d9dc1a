#include "frontend/tracking/relocalization.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <opengv/absolute_pose/NoncentralAbsoluteAdapter.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/absolute_pose/AbsolutePoseSacProblem.hpp>

#include "core/error.hpp"
#include "frontend/features/descriptor_distance.hpp"

namespace mvp {
namespace {

using SacProblem = opengv::sac_problems::absolute_pose::AbsolutePoseSacProblem;

struct Match {
  int camera;
  std::size_t keypoint;
  MapPointId point;
  int distance;  // between the descriptors
};

// For every keypoint, the candidate with the nearest descriptor, kept when it is near enough and clearly
// nearer than the second; a point matched twice keeps its better keypoint.
std::vector<Match> matchByDescriptor(const Map& map, const std::vector<MapPointId>& candidates,
                                     const std::vector<CameraFeatures>& frame, const RelocalizationParams& params) {
  std::vector<const MapPoint*> points;
  points.reserve(candidates.size());
  for (const MapPointId id : candidates) points.push_back(&map.mapPoint(id));
  std::vector<Match> matches;
  std::unordered_map<MapPointId, std::size_t> match_of_point;
  for (std::size_t c = 0; c < frame.size(); ++c) {
    for (std::size_t k = 0; k < frame[c].size(); ++k) {
      int best = std::numeric_limits<int>::max(), second = best;
      const MapPoint* best_point = nullptr;
      for (const MapPoint* point : points) {
        const int d = descriptorDistance(frame[c].descriptor(k), point->descriptor.ptr<unsigned char>());
        if (d < best) {
          second = best;
          best = d;
          best_point = point;
        } else if (d < second) {
          second = d;
        }
      }
      if (!best_point || best > params.max_descriptor_distance || best > params.ratio * second) continue;
      const Match match{static_cast<int>(c), k, best_point->id, best};
      const auto [it, inserted] = match_of_point.try_emplace(best_point->id, matches.size());
      if (inserted) {
        matches.push_back(match);
      } else if (best < matches[it->second].distance) {
        matches[it->second] = match;
      }
    }
  }
  return matches;
}

}  // namespace

RelocalizationParams RelocalizationParams::fromConfig(const ConfigNode& node) {
  RelocalizationParams p;
  p.max_descriptor_distance = node.getInRange<int>("max_descriptor_distance", p.max_descriptor_distance, 0, 256);
  p.ratio = node.getInRange<double>("ratio", p.ratio, 0.0, 1.0);
  p.min_matches = node.getInRange<int>("min_matches", p.min_matches, 3, 100000);
  p.inlier_angle_deg = node.getInRange<double>("inlier_angle_deg", p.inlier_angle_deg, 0.001, 10.0);
  p.ransac_iterations = node.getInRange<int>("ransac_iterations", p.ransac_iterations, 1, 1000000);
  p.min_ransac_inliers = node.getInRange<int>("min_ransac_inliers", p.min_ransac_inliers, 3, 100000);
  return p;
}

RelocalizationResult relocalize(const Map& map, const std::vector<MapPointId>& candidates,
                                const std::vector<CameraFeatures>& frame, const Rig& rig,
                                const RelocalizationParams& params, const LocalMapTrackingParams& tracking) {
  if (frame.size() != rig.cameras.size()) {
    throw Error("relocalization", "", "the frame has " + std::to_string(frame.size()) + " cameras, the rig " +
                                          std::to_string(rig.cameras.size()));
  }
  RelocalizationResult result;
  const std::vector<Match> matches = matchByDescriptor(map, candidates, frame, params);
  result.matches = matches.size();
  if (matches.size() < static_cast<std::size_t>(params.min_matches)) {
    result.failure = "too few descriptor matches";
    return result;
  }
  opengv::bearingVectors_t bearings;
  std::vector<int> cameras;
  opengv::points_t points;
  for (const Match& m : matches) {
    bearings.push_back(frame[static_cast<std::size_t>(m.camera)].bearings[m.keypoint]);
    cameras.push_back(m.camera);
    points.push_back(map.mapPoint(m.point).position);
  }
  opengv::translations_t offsets;
  opengv::rotations_t rotations;
  for (const RigCamera& camera : rig.cameras) {
    offsets.push_back(camera.T_imu_cam.translation());
    rotations.push_back(camera.T_imu_cam.rotation());
  }
  opengv::absolute_pose::NoncentralAbsoluteAdapter adapter(bearings, cameras, points, offsets, rotations);
  opengv::sac::Ransac<SacProblem> ransac;
  ransac.sac_model_ = std::make_shared<SacProblem>(adapter, SacProblem::GP3P, /*randomSeed=*/false);
  ransac.threshold_ = 1.0 - std::cos(params.inlier_angle_deg * std::numbers::pi / 180.0);
  ransac.max_iterations_ = params.ransac_iterations;
  const bool found = ransac.computeModel();
  result.ransac_inliers = found ? ransac.inliers_.size() : 0;
  if (result.ransac_inliers < static_cast<std::size_t>(params.min_ransac_inliers)) {
    result.failure = "no pose with enough RANSAC inliers";
    return result;
  }
  const opengv::transformation_t& model = ransac.model_coefficients_;  // body in the world: [R | t]
  const SE3 T_world_imu(model.block<3, 3>(0, 0), model.col(3));
  result.tracked = trackLocalMap(map, candidates, frame, rig, T_world_imu, tracking);
  result.success = result.tracked.tracked;
  if (!result.success) result.failure = "the pose did not track the candidates";
  return result;
}

}  // namespace mvp
