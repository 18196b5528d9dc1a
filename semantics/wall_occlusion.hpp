#pragma once
// A wall is opaque: no point a keyframe's camera sees can lie behind it. A plane fitted across open space
// (a diagonal through the dense features of a room's corner, a plane bridging a doorway to the walls
// beyond) is seen through by the keyframe's own sight lines, and rejected. One keyframe sees little
// through a door or past a corner; so the sight lines of the keyframes around each tracked wall's re-fits
// are tallied against it too, where they pass through it and where they end on it. A real wall may have a
// door in its extent; open space is open along much of it: a wall is rejected when the stretches that
// lines mostly pass through make up most of the stretches with any evidence (or, optionally, when a given
// fraction of all its lines pass through).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "semantics/vertical_wall_fitter.hpp"

namespace mvp {

struct WallOcclusionParams {
  bool enabled = true;
  double behind_margin_m = 0.3;       // a point counts as behind the wall this far past its plane
  double end_margin_m = 0.1;          // sight lines grazing the wall's ends do not count
  double max_see_through_ratio = 0.25;  // of the wall's inliers
  int min_see_through = 5;            // fewer crossing sight lines never reject (triangulation outliers)
  // Across keyframes (tracked walls).
  bool across_keyframes = true;
  // Only keyframes within this many of the wall's last re-fit tally against it: drift between passes moves
  // an old wall off the points that later passes map on it, and their sight lines would seem to cross it.
  int tally_window_keyframes = 10;
  double ending_band_m = 0.1;             // a sight line ends on the wall when its point is this close to the plane
  int min_through_tracked = 10;           // fewer lines through never reject a wall
  double bin_m = 0.25;                    // the wall's extent in stretches of this length
  double min_open_m = 1.0;                // open stretches (lines through, none ending) shorter than this never reject (a door)
  double max_open_fraction = 0.5;         // of the stretches with evidence (open or with lines ending)
  // Or more lines through it than this fraction of all that met it (1 = never).
  double max_through_fraction = 1.0;
  // A gap in a fit's points that the fitter may bridge (fit.max_closed_gap_m) is open, a door, when at
  // least this many sight lines of the last gap_window_keyframes keyframes pass through it.
  int min_through_gap = 1;
  int gap_window_keyframes = 5;
  // A tracked wall is split at a doorway its stretches show: a run of stretches without solid evidence
  // at least door_min_m long (more than the tracker's extent gap, so the pieces stay apart) holding at
  // least door_min_open open ones, between pieces of at least door_min_piece_m with solid stretches.
  bool split_at_doors = true;
  double door_min_m = 0.75;
  int door_min_open = 2;
  double door_min_piece_m = 1.0;
  // A tracked wall whose stretches end in open space is trimmed there: a run at either end without solid
  // stretches, at least trim_min_m long and holding at least trim_min_open open ones, is cut off, unless
  // less than door_min_piece_m would be left. A fit that bridged a door at the end of a wall, or ran on
  // past its corner, left the tracked extent (the union of its re-fits) long. trim_min_open 0: a run
  // with no sight line ending on it goes too, whether lines passed through it or not (no evidence at all
  // over the wall's tracked life: a re-fit's reach past the points, not a wall).
  bool trim_open_ends = false;
  double trim_min_m = 0.5;
  int trim_min_open = 2;

  static WallOcclusionParams fromConfig(const ConfigNode& node);
};

// A camera centre and a map point it sees, world frame.
struct SightLine {
  Eigen::Vector3d camera_w;
  Eigen::Vector3d point_w;
};

// Where sight lines met a wall (horizontal world coordinates on its plane).
struct SightLineTally {
  std::vector<Eigen::Vector2d> through;  // crossings of lines through the segment (within extent and height) to a point behind it
  std::vector<Eigen::Vector2d> ending;   // points on the segment: within ending_band_m of the plane, inside its extent and height

  void add(const SightLineTally& other) {
    through.insert(through.end(), other.through.begin(), other.through.end());
    ending.insert(ending.end(), other.ending.begin(), other.ending.end());
  }
};
SightLineTally tallySightLines(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                               double z_min, double z_max, const std::vector<SightLine>& sight_lines,
                               const WallOcclusionParams& params);
// The segment p0-p1 in bin_m stretches, from p0: 'o' open (more lines passed through than ended on it; a
// stray point on a door frame or a mis-triangulated one does not close it), 's' solid (a line ended on it,
// at least as many as passed), '.' no evidence.
std::string stretchesOf(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                        const SightLineTally& tally, const WallOcclusionParams& params);
// The doorway of the stretches of a wall length_m long (split_at_doors), as distances from p0: [from_m,
// to_m]; the longest one when several qualify.
struct Doorway {
  double from_m = 0.0, to_m = 0.0;
  std::size_t begin = 0, end = 0;  // its stretches, [begin, end)
};
std::optional<Doorway> doorwayIn(const std::string& stretches, double length_m, const WallOcclusionParams& params);
// How much of the stretches of a wall length_m long to cut off at its p0 end and at its p1 end
// (trim_open_ends), metres; zero where it does not end in open space.
std::pair<double, double> openEnds(const std::string& stretches, double length_m, const WallOcclusionParams& params);
// True when a tracked wall's tally over keyframes says it is open space along most of the segment p0-p1.
bool isSeenThroughOverKeyframes(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                const SightLineTally& tally, const WallOcclusionParams& params);
// The same from the segment's stretches (stretchesOf), when the caller has them already.
bool isSeenThroughOverKeyframes(const SightLineTally& tally, const std::string& stretches,
                                const WallOcclusionParams& params);

// Sight lines that pass through the stretch from-to of the plane (between z_min and z_max) to a point
// behind it: in a gap of a fit's points, a door or open space rather than a stretch of wall with few points.
std::size_t linesThroughStretch(const VerticalPlane& plane, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                double z_min, double z_max, const std::vector<SightLine>& sight_lines,
                                const WallOcclusionParams& params);

// Sight lines that pass through the wall's segment (within its extent and height) to a point behind it.
std::size_t seeThroughCount(const FittedWall& wall, const std::vector<SightLine>& sight_lines,
                            const WallOcclusionParams& params);
bool isSeenThrough(const FittedWall& wall, const std::vector<SightLine>& sight_lines, const WallOcclusionParams& params);

}  // namespace mvp
