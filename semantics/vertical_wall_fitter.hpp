#pragma once
// Vertical walls from wall-labelled map points (paper Sec. III-C): in the gravity-aligned frame a wall is
// a vertical plane, azimuth and distance only, so two points are a minimal sample. Sequential RANSAC with
// MSAC scoring finds the best plane, which is accepted only as one contiguous wall segment: its inliers
// are split where they leave a gap along the wall, the largest run is the wall (refitted by least
// squares), and only its points are removed before the next search, so two collinear walls separated by
// a door or a gap come out as two walls. A best plane whose segment fails (a line through scattered
// clutter) does not end the search: its points are set aside and the search goes on.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/config/config.hpp"
#include "core/variables/vertical_plane.hpp"

namespace mvp {

struct WallFitParams {
  double inlier_threshold_m = 0.05;  // MSAC threshold on the distance to the plane
  int iterations = 300;              // hypotheses per wall
  int min_inliers = 12;              // points of one contiguous segment
  double min_length_m = 1.0;         // extent of the segment along the wall
  // The segment's points must have been seen from in front of it: the median angle between their mean
  // viewing direction (horizontal) and the wall's normal must stay below this. Depth errors smear a
  // structure's points along the rays that triangulated them, into lines that point at the cameras:
  // seen edge-on, they are not walls.
  double max_view_angle_deg = 60.0;
  // The same from the fitting keyframe: the angle between the normal and the ray from the viewpoint to
  // the segment's midpoint. A true wall seen edge-on now is fitted again from a better place.
  double max_incidence_deg = 75.0;
  double max_gap_m = 0.6;            // a larger gap between consecutive inliers splits the segment
  // ... unless it is at most this long and the caller finds it closed (no sight line through it): the
  // wall's points are sparse there, it is no door. <= max_gap_m: every larger gap splits.
  double max_closed_gap_m = 1.2;
  // A closed gap is bridged only to at least this many points beyond it: a stray point or two past a
  // featureless stretch is no evidence that the wall goes on, and bridged to, they ran walls past their
  // end and across doors. 1: every closed gap is bridged.
  int min_points_past_closed_gap = 3;
  bool contiguity_check = true;      // off: all inliers form the wall, whatever their gaps
  double min_sample_separation_m = 0.3;  // two-point samples closer than this define no direction
  int max_walls = 12;
  // Best hypotheses whose segment fails the tests (too few points, too short) before the search gives
  // up; each failure removes that segment's points, so the next search sees the walls beside it.
  int max_rejections = 10;
  std::uint64_t seed = 1;

  static WallFitParams fromConfig(const ConfigNode& node);
};

// Whether the stretch `from`-`to` of a vertical plane, between heights z_min and z_max, is open: a door
// or a gap the caller's sight lines pass through. Asked for gaps between max_gap_m and max_closed_gap_m.
using GapIsOpen = std::function<bool(const VerticalPlane& plane, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                     double z_min, double z_max)>;

struct FittedWall {
  VerticalPlane plane;            // normal towards the side its points were seen from (and the viewpoint)
  Eigen::Vector2d p0, p1;         // segment ends in the plane, horizontal coordinates
  double z_min = 0.0, z_max = 0.0;
  std::vector<std::size_t> inliers;  // indices into the fitted points
  double rms_m = 0.0;
  double incidence_deg = 0.0;   // angle between the normal and the ray from the viewpoint to the midpoint
  double view_angle_deg = 0.0;  // median angle between the inliers' viewing directions and the normal (0 without them)
};

// `points`: wall-labelled points, world frame with z up. `viewpoint`: the keyframe's camera. A wall faces
// the side its points were seen from (`viewing_directions`: each point's mean viewing direction, from the
// cameras to the point; they also drive the view-angle test; empty = the viewpoint's side and no test, a
// zero direction is unknown). A wall that faces away from the viewpoint is not returned: it is the far face of
// a partition, still in the local map from the room beyond, which the viewpoint does not see; oriented
// by the viewpoint it was measured a partition's thickness behind the face the viewpoint does see.
// `gap_is_open` judges the gaps that max_closed_gap_m lets bridge; without it they split.
std::vector<FittedWall> fitVerticalWalls(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint,
                                         const WallFitParams& params,
                                         const std::vector<Eigen::Vector3d>& viewing_directions = {},
                                         const GapIsOpen& gap_is_open = {});

}  // namespace mvp
