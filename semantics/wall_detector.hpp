#pragma once
// The wall module's core, independent of how the map is stored: per frame it takes the labels of the
// local-map points it saw (at their projections), per keyframe it fits walls to the local map's wall
// points and tracks them. The pipeline module around it gives it the map's points, poses and label
// images; walls.json and the association read its tracker.
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "core/config/config.hpp"
#include "semantics/point_labeler.hpp"
#include "semantics/vertical_wall_fitter.hpp"
#include "semantics/wall_crossing.hpp"
#include "semantics/wall_occlusion.hpp"
#include "semantics/wall_photo_consistency.hpp"
#include "semantics/wall_tracker.hpp"

namespace mvp {

struct WallDetectorParams {
  PointLabelerParams labels;
  WallFitParams fit;
  WallTrackParams track;
  WallOcclusionParams occlusion;
  WallCrossingParams crossing;
  WallPhotoParams photometric;
  double local_radius_m = 10.0;  // wall points farther than this (horizontally) from the keyframe are not fitted

  // Children `labels`, `fit`, `track`, `occlusion`, `crossing`, `photometric` and the key local_radius_m, all optional.
  static WallDetectorParams fromConfig(const ConfigNode& node);
};

// One map point seen in one frame, with the label of its pixel.
struct LabelledObservation {
  std::uint64_t point = 0;
  Eigen::Vector3d point_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d camera_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d viewing_normal_w = Eigen::Vector3d::UnitX();  // the point's mean viewing direction
  SemanticClass label = SemanticClass::Unknown;
};

struct MapPointPosition {
  std::uint64_t point = 0;
  Eigen::Vector3d position_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d viewing_normal_w = Eigen::Vector3d::Zero();  // mean viewing direction; zero = unknown
};

class WallDetector {
 public:
  explicit WallDetector(const WallDetectorParams& params)
      : params_(params), labeler_(params.labels), tracker_(params.track) {}

  void observe(const std::vector<LabelledObservation>& observations);
  // Points the SLAM fused, (merged away, kept): the labels of the first join the second's.
  void mergePoints(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& merges);
  // Fits the wall points among `local_points` (current positions, e.g. after local BA) at keyframe
  // `keyframe` whose body pose is `T_world_body` and whose camera centre is `camera_w`; fits the
  // keyframe's own `sight_lines` see through are dropped (occlusion); tracked walls that the sight
  // lines of their keyframes have, together, seen through, or that cross a better-supported wall are
  // rejected. With the photometric check on, `view` (this keyframe's images) and `recent` (earlier
  // keyframes', current poses) cut fits at stretches the images say are not on the plane. Returns the
  // fits kept.
  std::vector<FittedWall> keyframe(std::uint64_t keyframe, const SE3& T_world_body, const Eigen::Vector3d& camera_w,
                                   const std::vector<MapPointPosition>& local_points,
                                   const std::vector<SightLine>& sight_lines = {}, const PhotoView* view = nullptr,
                                   const std::vector<const PhotoView*>& recent = {});
  std::size_t fitsSeenThrough() const { return seen_through_; }
  std::size_t wallsRejected() const { return open_space_; }  // tracked walls rejected as open space, now
  std::size_t wallsCrossingStronger() const { return crossing_; }  // tracked walls rejected for crossing a stronger one, now
  std::size_t wallsSplitAtDoorways() const { return doorways_; }  // splits so far
  std::size_t wallsTrimmedAtOpenEnds() const { return trimmed_; }  // trims so far
  std::size_t fitsPhotoJudged() const { return photo_judged_; }    // fits the photometric check had views for
  std::size_t fitsPhotoDropped() const { return photo_dropped_; }  // ... found mostly off their plane
  std::size_t fitsPhotoCut() const { return photo_cut_; }          // ... cut at stretches off their plane

  bool isWallPoint(std::uint64_t point) const;
  const WallTracker& tracker() const { return tracker_; }
  void carry(const std::map<std::uint64_t, SE3>& delta_by_keyframe) { tracker_.carry(delta_by_keyframe); }
  void rescale(double scale) { tracker_.rescale(scale); }

 private:
  // The tracked wall's evidence of open space, with this keyframe's sight lines tallied.
  bool isOpenSpace(TrackedWall& wall, const std::vector<SightLine>& sight_lines, const PhotoView* view,
                   const std::vector<const PhotoView*>& recent) const;
  bool crossesAStrongerWall(TrackedWall& wall) const;
  std::vector<FittedWall> photoChecked(std::vector<FittedWall> walls, const std::vector<Eigen::Vector3d>& points,
                                       const WallFitParams& fit, const PhotoView& view,
                                       const std::vector<const PhotoView*>& recent);

  WallDetectorParams params_;
  PointLabeler labeler_;
  WallTracker tracker_;
  std::unordered_map<std::uint64_t, PointLabelState> labels_;
  std::deque<std::vector<SightLine>> recent_sight_lines_;  // the last keyframes', for the fitter's gaps
  std::size_t seen_through_ = 0;
  std::size_t open_space_ = 0;
  std::size_t crossing_ = 0;
  std::size_t doorways_ = 0;
  std::size_t trimmed_ = 0;
  std::size_t photo_judged_ = 0, photo_dropped_ = 0, photo_cut_ = 0;
};

}  // namespace mvp
