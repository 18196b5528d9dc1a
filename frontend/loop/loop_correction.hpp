#pragma once
// Loop correction (ORB-SLAM3's CorrectLoop, 4 DoF as in its inertial mode): the essential graph of the
// map, the temporal chain and the strong covisibility edges as the SLAM estimate has them now plus every
// loop edge found so far, is optimized in yaw and translation with the map's first keyframe held (the
// map stays in its frame: the plan frame when anchored) and the keyframes' plan priors as targets (Step 3
// of the plan integration enters here). The drift closed by the loop spreads along the path by the edges'
// sigmas, which grow with the motion between keyframes. The write-back moves keyframes, velocities and
// map points; the caller fuses the duplicated points of the two sides afterwards.
#include <map>
#include <vector>

#include "backend/relative_edge_sigmas.hpp"
#include "core/config/config.hpp"
#include "core/geometry/pose4dof.hpp"
#include "frontend/map/map.hpp"

namespace mvp {

// Keyframe `current` seen from `loop`: current's yaw and translation in loop's yaw frame.
struct LoopEdge {
  KeyFrameId loop = 0;
  KeyFrameId current = 0;
  Pose4Dof relative;
};

struct LoopCorrectionParams {
  RelativeEdgeSigmas sigmas;        // temporal and covisibility edges, as in the plan's pose graphs
  int strong_covisibility = 100;    // ORB-SLAM3's essential graph: keyframes sharing 100 points
  // Ours: the verified pose holds to the relocalization's accuracy, ~1 cm and 0.1 deg with 40+ inliers.
  double loop_sigma_yaw_rad = 0.002;
  double loop_sigma_m = 0.02;
  // The paper's Step 3: of the keyframes' plan priors only those from exterior walls enter the essential
  // graph (an exterior face is built where planned; an interior one may be off by centimetres).
  bool exterior_priors_only = true;

  // Keys: the RelativeEdgeSigmas keys, strong_covisibility, loop_sigma_yaw_rad, loop_sigma_m, exterior_priors_only.
  static LoopCorrectionParams fromConfig(const ConfigNode& node);
};

struct LoopSolution {
  std::map<KeyFrameId, SE3> before, after;  // T_world_imu of every keyframe solved
  double initial_cost = 0.0, final_cost = 0.0;
};

// The caller holds the map's shared lock. Throws mvp::Error on a map without keyframes.
LoopSolution solveLoopCorrection(const Map& map, const std::vector<LoopEdge>& loops, const LoopCorrectionParams& params);

struct LoopWriteBack {
  std::size_t keyframes_moved = 0, points_moved = 0;
  SE3 newest_delta;  // the motion of the newest keyframe, for state kept outside the map
};

// Each keyframe of the solution moves by after * before^-1, one made since the solve by the newest
// solved one's; velocities rotate with their keyframes; a map point moves with its reference keyframe (its
// newest observer when that one is gone). Plan-prior targets stay: they are where the plan puts the
// keyframe. The caller holds the map's unique lock.
LoopWriteBack applyLoopSolution(Map& map, const LoopSolution& solution);

}  // namespace mvp
