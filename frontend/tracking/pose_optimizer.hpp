#pragma once
// Motion-only optimization of one rig frame against the map (the pose step of tracking): the body pose
// X is free, the map points are fixed, and every matched keypoint of every camera gives a reprojection
// factor through that camera's model with the pose X * T_imu_cam, so both hemispheres constrain the
// same body pose. Outliers are rejected in rounds: after each round every observation (also those
// rejected before) is classified by its chi-square at the current pose, and the next round uses the
// inliers only (ORB-SLAM3's scheme: 4 rounds of 10 iterations, robust loss but in the last round).
#include <optional>
#include <vector>

#include "core/config/config.hpp"
#include "core/rig.hpp"
#include "factors/reprojection_factor.hpp"
#include "frontend/features/scale_pyramid.hpp"

namespace mvp {

struct PoseObservation {
  int camera = 0;
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();  // keypoint, pixels
  int level = 0;                                 // pyramid level: sigma grows with its scale
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
};

struct PoseOptimizerParams {
  double pixel_sigma = 1.0;       // at level 0
  double chi2_threshold = 5.991;  // 95 % of chi-square with 2 DoF (ORB-SLAM3)
  int rounds = 4;                 // ORB-SLAM3 PoseOptimization
  int iterations_per_round = 10;
  ReprojectionResidual residual = ReprojectionResidual::kPixel;

  // Keys: pixel_sigma, chi2_threshold, rounds, iterations_per_round, residual (pixel | bearing).
  static PoseOptimizerParams fromConfig(const ConfigNode& node);
};

struct PoseOptimizationResult {
  SE3 T_world_imu;
  std::vector<bool> inliers;  // per observation
  std::size_t inlier_count = 0;
};

// A prior on the body pose: the IMU's prediction once it is initialized (the inertial factor to the
// last keyframe with that keyframe's state held, as ORB-SLAM3's PoseInertialOptimizationLastKeyFrame,
// reduced to the pose it implies).
struct PosePrior {
  SE3 pose;
  double sigma_rotation_rad = 1.0;
  double sigma_translation_m = 1.0;
};

// Needs at least 3 observations that project at `initial`; throws mvp::Error otherwise. When a later
// round leaves fewer than 3 inliers the rounds stop there (the caller judges the inlier count). The prior, when
// given, enters every round; the inlier test is on the observations only.
PoseOptimizationResult optimizePose(const Rig& rig, const SE3& initial, const std::vector<PoseObservation>& observations,
                                    const ScalePyramid& pyramid, const PoseOptimizerParams& params,
                                    const std::optional<PosePrior>& prior = std::nullopt);

}  // namespace mvp
