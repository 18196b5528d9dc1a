#pragma once
// A wall is a surface: every view that sees it sees the same texture on it. Sample a grid of points on a
// fitted wall and look them up in the images of two keyframes some way apart: on the wall the two
// samples agree (high normalized cross-correlation, whatever the exposure), across a doorway or a corner
// they do not, because what the cameras see there lies behind the plane and moves with the viewpoint.
// This tells what sparse points and sight lines cannot: a plane fitted across a door no sight line
// passed through, a diagonal through a room's corner, a wall run past the end of its face.
//
// Judged per stretch of the fit (bin_m along the wall), each from cells of cell_height_m: a cell is
// consistent when one partner view correlates with the fitting view, inconsistent when none does, and
// without evidence when too few samples land in both images or its texture is too faint. The fit is
// cut where a run of inconsistent stretches is at least min_cut_m long; the pieces keep their inliers
// and must still hold the fitter's segment (min_inliers, min_length_m); a fit mostly inconsistent is
// dropped. Views that do not see the wall (too few of their matched points on it) give no evidence.
#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/camera_model.hpp"
#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"
#include "semantics/vertical_wall_fitter.hpp"
#include "semantics/wall_occlusion.hpp"

namespace mvp {

struct WallPhotoParams {
  bool enabled = false;
  double sample_step_m = 0.05;  // grid on the wall; ~4 px at 3 m with the Hilti lenses (230 px/rad)
  double bin_m = 0.25;          // stretches along the wall, as the sight-line stretches
  double cell_height_m = 0.5;   // a stretch's cells; a doorway leaves only the lintel's cells consistent
  double smoothing_px = 1.5;    // Gaussian sigma: pose and plane errors of a pixel or two still correlate
  // Minus a blur this wide (0 = none): shading and exposure gradients correlate between any two views of
  // a region, aligned or not; only the fine texture tells whether the samples line up.
  double background_px = 6.0;
  int min_samples = 20;         // of a cell, landing in both images
  double min_contrast = 2.0;    // grey-level standard deviation of a cell in both views (0-255)
  double consistent_ncc = 0.5;
  double inconsistent_ncc = 0.2;
  double max_incidence_deg = 70.0;  // rays more grazing than this off the wall's normal sample nothing
  int min_visible_points = 5;       // a view sees the wall when this many of its sight lines end on it
  double min_baseline_m = 0.3;      // partners closer than this to the fitting view show too little parallax
  int partners = 2;                 // the recent keyframes farthest from the fitting one (within window)
  int window_keyframes = 20;
  double min_cut_m = 0.75;          // inconsistent runs this long cut the fit (a door is 0.8-1 m)
  double max_inconsistent_fraction = 0.5;  // of the stretches with evidence: more drops the fit
  double min_inconsistent_m = 1.0;         // ... when they are at least this long together
  // Tracked walls: at every keyframe that sees one (within the occlusion tally's window), each stretch
  // judged inconsistent adds this many crossings to its sight-line tally, so the images open a doorway
  // or a wall's run past its end that the sparse sight lines left closed, for the split at doorways and
  // the trim of open ends. Consistent stretches add nothing: their endings (a door's lintel is
  // consistent) outvoted the few sight lines through a door and walls grew across doors. 0 = off.
  int tracked_votes = 2;
  bool cut_fits = true;  // the per-fit cut above; off = the tracked walls' votes only

  static WallPhotoParams fromConfig(const ConfigNode& node);
};

// One rig camera of a keyframe: its model, pose in the body frame, validity mask and smoothed image.
struct PhotoCamera {
  std::shared_ptr<const CameraModel> model;
  SE3 T_body_cam;
  cv::Mat valid_mask;  // 255 valid; empty = all valid
  cv::Mat image;       // CV_32F, smoothed; empty when the keyframe has no image of this camera
};

// A keyframe's images and what it saw, in the world frame of the map.
struct PhotoView {
  std::uint64_t keyframe = 0;
  SE3 T_world_body;
  std::vector<PhotoCamera> cameras;
  std::vector<SightLine> sight_lines;
};

// The camera's grey image, converted and smoothed for sampling.
cv::Mat photoImage(const cv::Mat& image, const WallPhotoParams& params);

// Per stretch of the wall p0-p1 (from the lower end along (-n_y, n_x), as stretchesOf): 'c' consistent,
// 'x' inconsistent, '.' no evidence. Empty when `view` does not see the wall or no partner does.
std::string photoStretches(const FittedWall& wall, const PhotoView& view, const std::vector<const PhotoView*>& partners,
                           const WallPhotoParams& params, const WallOcclusionParams& occlusion);

// The partners of `view` among `recent`: those that see the wall, at least min_baseline_m away, farthest first.
std::vector<const PhotoView*> photoPartners(const FittedWall& wall, const PhotoView& view,
                                            const std::vector<const PhotoView*>& recent, const WallPhotoParams& params,
                                            const WallOcclusionParams& occlusion);

// The inconsistent stretches of `stretches` (photoStretches of the segment p0-p1 of `plane`) as sight-line
// evidence: tracked_votes crossings at the centre of each 'x' stretch.
SightLineTally photoVotes(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                          const std::string& stretches, const WallPhotoParams& params);

// What is left of the fit after its stretches' verdict: itself, pieces of it, or nothing. `points` are
// the fitted points the inliers index.
std::vector<FittedWall> cutAtInconsistentStretches(const FittedWall& wall, const std::string& stretches,
                                                   const std::vector<Eigen::Vector3d>& points, const WallFitParams& fit,
                                                   const WallPhotoParams& params);

}  // namespace mvp
