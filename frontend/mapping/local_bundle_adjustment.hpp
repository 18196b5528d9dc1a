#pragma once
// Local bundle adjustment through the backend, visual and visual-inertial.
//
// Visual: the poses of a window of keyframes and every point they observe are optimized; the other
// keyframes that observe those points take part with fixed poses (they hold the gauge, and the scale of
// a map not yet inertial). Reprojection factors for every observation in every rig camera (pose
// X(kf) * T_imu_cam), Huber loss; afterwards observations with a chi-square above the threshold (or
// whose point no longer projects) are removed from the map.
//
// Visual-inertial (ORB-SLAM3's LocalInertialBA): the window is a run of consecutive keyframes whose
// poses, velocities and biases are free; each is tied to its previous keyframe by the
// imu_preintegration and bias_random_walk factors. The keyframe before the window enters with its
// whole state fixed (it holds position and yaw, gravity holds roll and pitch); without one (the window
// starts at the map's first keyframe, the full inertial BA after initialization) the first pose is
// fixed and its bias held by a zero-mean prior. Points and fixed observers as in the visual case. A
// window keyframe the plan integration corrected keeps its target as a plan_prior factor (the local-BA
// profile of the paper's table), so later optimizations do not undo the correction.
//
// Locking: without an UnlockedSolve the caller holds the map's unique lock. With one, the adjustment
// takes the locks itself: it reads the map under a shared lock, solves holding none (tracking goes on)
// and writes back under the unique lock, unless `still_valid`, asked under that lock, says the map was
// moved meanwhile (a plan correction): the solution is then dropped. Points and observations erased
// meanwhile are skipped. `after_write_back`, when set, is called under that lock once the solution is
// written, with each written keyframe's motion (new pose * old pose^-1) and the points the solve held:
// what was added to the map meanwhile can follow.
#include <functional>
#include <map>
#include <set>
#include <vector>

#include "core/config/config.hpp"
#include "factors/imu_preintegrator.hpp"
#include "factors/plan_prior_factor.hpp"
#include "frontend/map/map.hpp"

namespace mvp {

struct LocalBundleAdjustmentParams {
  double pixel_sigma = 1.0;       // at level 0 (ORB-SLAM3)
  double chi2_threshold = 5.991;  // ORB-SLAM3, 2 DoF at 95 %
  int max_iterations = 10;        // ORB-SLAM3 monocular local BA
  // Inertial: a keyframe's preintegration is integrated again when the bias it was linearized about
  // moved more than this (rad/s or m/s^2, max component) from the estimate.
  double reintegrate_bias_change = 0.01;
  // Inertial, window without a fixed predecessor: a zero-mean prior on the first bias (the inertial
  // initializer's sigmas).
  double bias_prior_gyro = 0.1;    // rad/s
  double bias_prior_accel = 0.05;  // m/s^2
  bool plan_priors = true;  // false: the plan_integration's no_persistence ablation
  PlanPriorWeights plan_prior_weights = PlanPriorWeights::localBundleAdjustment();

  // Keys: pixel_sigma, chi2_threshold, max_iterations, reintegrate_bias_change, bias_prior_gyro,
  // bias_prior_accel, plan_priors, plan_prior {s, tau, lambda_r}; all optional.
  static LocalBundleAdjustmentParams fromConfig(const ConfigNode& node);
};

struct UnlockedSolve {
  std::function<bool()> still_valid;
  std::function<void(const std::map<KeyFrameId, SE3>& moved, const std::set<MapPointId>& points)> after_write_back;
};

struct LocalBundleAdjustmentSummary {
  std::size_t keyframes_optimized = 0;
  std::size_t keyframes_fixed = 0;
  std::size_t points = 0;
  std::size_t observations = 0;
  std::size_t observations_removed = 0;
  std::size_t inertial_factors = 0;
  std::size_t plan_priors = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  bool discarded = false;  // the map moved during an unlocked solve: nothing written back
};

// Throws mvp::Error for a window keyframe that is not in the map, or when nothing holds the gauge (no
// keyframe outside the window observes the window's points and the window has fewer than two keyframes).
LocalBundleAdjustmentSummary localBundleAdjustment(Map& map, const std::vector<KeyFrameId>& window, const Rig& rig,
                                                   const LocalBundleAdjustmentParams& params,
                                                   const UnlockedSolve* unlocked = nullptr);

// `window`: keyframes in time order, each one's `previous` the one before it (the first's may lie
// outside the window). Every window keyframe but a first without predecessor needs its preintegration.
// Throws mvp::Error otherwise.
LocalBundleAdjustmentSummary localInertialBundleAdjustment(Map& map, const std::vector<KeyFrameId>& window,
                                                           const Rig& rig, const LocalBundleAdjustmentParams& params,
                                                           const UnlockedSolve* unlocked = nullptr);

}  // namespace mvp
