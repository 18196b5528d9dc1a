#pragma once
// Walls across keyframes (paper Sec. III-C): a wall fitted at a keyframe either re-fits a known wall
// (same facing, same plane within tolerances, overlapping or nearly touching extent) or starts a new,
// tentative one. A wall is confirmed once it has been re-fitted consistently at enough keyframes (and
// not rejected as open space);
// confirmed walls are the detected walls W_s handed to the association. Each observing keyframe keeps
// the wall as it measured it in its own frame, for the plane-projection factor. Tentative walls that stop
// being re-fitted are dropped; walls that grow into each other are merged.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"
#include "semantics/vertical_wall_fitter.hpp"
#include "semantics/wall_occlusion.hpp"

namespace mvp {

struct WallTrackParams {
  double angle_tolerance_deg = 5.0;
  double distance_tolerance_m = 0.15;  // between the planes, at the new fit's midpoint
  // Largest gap along the wall between the extents of one wall: the fitter's segment gap, so the tracker
  // does not join what the fitter split (two pieces of a wall either side of a door, whose lintel keeps
  // each fit's points on one plane).
  double extent_gap_m = 0.6;
  int confirm_fits = 3;                // keyframes that re-fit a wall before it is confirmed
  int drop_after_keyframes = 10;       // a tentative wall not re-fitted for this many keyframes is dropped

  static WallTrackParams fromConfig(const ConfigNode& node);
};

// Rejected: the sight lines of its keyframes pass through it (wall_occlusion.hpp); it keeps absorbing its
// re-fits, so it does not come back as a new wall, and returns to its state when the evidence turns.
enum class WallState { Tentative, Confirmed, Rejected };

// The wall as one keyframe fitted it: n_b . p_b = d_b in the keyframe (body) frame.
struct WallMeasurement {
  std::uint64_t keyframe = 0;
  Eigen::Vector3d normal_body = Eigen::Vector3d::UnitX();
  double distance_body = 0.0;
  int inliers = 0;
};

struct TrackedWall {
  int id = 0;
  WallState state = WallState::Tentative;
  VerticalPlane plane;     // world; from the best-supported fit
  Eigen::Vector2d p0, p1;  // extent in the world, on the plane
  double z_min = 0.0, z_max = 0.0;  // heights its fits' inliers spanned
  int best_inliers = 0;
  // Where the sight lines of the keyframes around its re-fits passed through it and ended on it (world,
  // horizontal; the occlusion check across keyframes).
  SightLineTally sight_lines;
  std::string stretches;  // its extent in stretches as the last open-space judgement saw them (stretchesOf)
  bool crosses_stronger = false;  // it crosses a better-supported wall, now (wall_crossing.hpp)
  std::vector<WallMeasurement> measurements;  // one per observing keyframe, in keyframe order
  std::uint64_t last_keyframe = 0;
  std::uint64_t last_update = 0;  // index of the update() call that last re-fitted it
};

class WallTracker {
 public:
  explicit WallTracker(const WallTrackParams& params) : params_(params) {}

  // The walls fitted (world frame) at keyframe `keyframe`, whose body pose is `T_world_body`. Keyframe ids
  // must increase.
  void update(std::uint64_t keyframe, const SE3& T_world_body, const std::vector<FittedWall>& fits);

  const std::vector<TrackedWall>& walls() const { return walls_; }
  // Keyframes moved (world to world, by keyframe id; the plan integration): each wall moves with its
  // best-supported keyframe, as at the end of the run. Its keyframe-frame measurements stay.
  void carry(const std::map<std::uint64_t, SE3>& delta_by_keyframe);
  // The map's lengths multiplied by `scale` about the world origin, as an IMU refinement rescales every
  // point and keyframe: each wall's world geometry and every keyframe-frame distance scale with it.
  void rescale(double scale);
  std::vector<const TrackedWall*> confirmed() const;
  // Keyframes (update() calls) since `wall` was last re-fitted: 0 when the latest one re-fitted it.
  std::uint64_t keyframesSinceRefit(const TrackedWall& wall) const { return keyframes_seen_ - wall.last_update; }
  // Lets `seen_through` look at (and update) every wall: those it says are open space become Rejected, the
  // others leave Rejected (confirmed again when re-fitted often enough). Returns how many are rejected.
  std::size_t judge(const std::function<bool(TrackedWall&)>& seen_through);
  // Splits every wall not rejected at the doorway `doorway` finds in it (distances from its p0): a wall
  // does not run through a door. Both pieces keep the plane, the measurements and the state; the sight
  // lines and the stretches go with the piece they met, and the piece more lines ended on keeps the id.
  // Returns how many walls were split.
  std::size_t splitAtDoorways(const std::function<std::optional<Doorway>(const TrackedWall&)>& doorway);
  // Shortens every wall not rejected by what `open_ends` says to cut off at its p0 and p1 ends (metres):
  // a wall does not run on into open space. Its sight lines stay (a re-fit that extends it again meets
  // them at the next judgement) and `stretches` gives its stretches anew. Returns how many walls were trimmed.
  std::size_t trimEnds(const std::function<std::pair<double, double>(const TrackedWall&)>& open_ends,
                       const std::function<std::string(const TrackedWall&)>& stretches);

 private:
  bool sameWall(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                const TrackedWall& wall) const;
  void absorb(TrackedWall* into, TrackedWall&& other) const;
  void mergeDuplicates();

  WallTrackParams params_;
  std::vector<TrackedWall> walls_;
  std::uint64_t keyframes_seen_ = 0;
  int next_id_ = 0;
};

const char* toString(WallState state);

// The wall carried rigidly by `delta` (world to world, e.g. how its keyframe moved between the fit and
// the end of the run), kept vertical: the plane and extent move, the keyframe-frame measurements stay.
TrackedWall movedBy(const TrackedWall& wall, const SE3& delta);
// `wall` with its world geometry scaled by `scale` about the world origin (its measurements unchanged).
TrackedWall scaledBy(const TrackedWall& wall, double scale);
// The measurement with the most inliers (the fit the wall's plane comes from); the wall must have one.
const WallMeasurement& bestMeasurement(const TrackedWall& wall);

}  // namespace mvp
