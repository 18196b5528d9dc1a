#pragma once
// Cross-camera metric seeding (paper Sec. III-B, "Fast initialization"): a first map from one rig frame.
// Two back-to-back fisheyes of more than 180 degrees share a narrow peripheral band. A front-camera
// feature in that band is searched in the back image along its epipolar curve, sampled over a set of
// depth hypotheses (the rig's calibrated baseline makes the curve metric): at each hypothesis the
// feature's patch is carried point by point into the back image (unproject, place at that depth,
// project), which undoes the two lenses' different distortion, and scored by normalized cross
// correlation. A clear, unique peak away from the ends of the depth range gives the feature's range.
// Their median sets the scale, and every other feature of every camera is placed at that range along
// its ray. The map is thus roughly metric from the first frame, also when the sequence starts at rest
// or turning in place; the first inertial BA then recovers the depths and the scale.
//
// Descriptors are not used for the match: in the band a feature is near one lens's edge, where its
// ORB patch runs into the black beyond the mask, and the other camera rarely detects the same corner
// in so thin a ring (on the demo rig, 0 of ~100 band features matched by descriptor). On a thin band
// (the Hilti rigs': 10-15 px) the frame's ORB extractor finds no feature at all, its patch and border
// being wider than the band; so when the features give too few matches, corners are detected in the
// band itself (Shi-Tomasi, 3 x 3 blocks), searched the same way, and their ranges join the median.
// They have no descriptor, so they are not map points.
//
// The band is narrow (a few degrees on the Hilti rigs' masks, 20 degrees of the demo rig's images,
// cut by the image borders) and its depths come from a baseline of centimetres, so the seeded scale is
// coarse: the inertial initialization takes it as a prior (`seed_log_scale_sigma`), not as a fact.
//
// The caller holds the map's unique lock (see map.hpp).
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/rig.hpp"
#include "frontend/initialization/monocular_map_initializer.hpp"
#include "frontend/map/map.hpp"

namespace mvp {

struct CrossCameraSeedingParams {
  int front_camera = 0;
  int back_camera = 1;
  // Depth hypotheses, log-spaced: the epipolar curve is sampled at their projections.
  double min_depth_m = 0.3;
  double max_depth_m = 30.0;
  int depth_hypotheses = 64;       // ~8 % apart: finer than the parabola refinement needs
  int patch_radius_px = 3;         // 7 x 7 patches
  double min_patch_stddev = 4.0;   // grey levels: flatter patches match anywhere
  double min_ncc = 0.9;
  // Uniqueness: the best score elsewhere on the curve (more than `peak_separation_px` from the peak)
  // must stay this far below the peak.
  double min_ncc_margin = 0.1;
  double peak_separation_px = 2.0;
  int min_matches = 10;            // fewer: the pair strategies carry on
  // Corners detected in the band of each camera when its ORB features give fewer than min_matches
  // (0: ORB features only).
  int band_corners = 100;
  double band_corner_quality = 0.01;       // of the band's strongest corner (goodFeaturesToTrack)
  double band_corner_min_distance_px = 3.0;
  // Ours: on the Hilti rig's thin band, where both lenses image at their edge, true matches score
  // lower: of its corners a peak of 0.9 kept 1-6 a frame, 0.75 8-20, and the ranges kept their spread
  // (quartiles 1.50 / 1.73 / 2.16 m at 0.7-0.9 alike); the margin keeps a match unique.
  double band_corner_min_ncc = 0.75;
  // Log-scale standard deviation the seed's scale gets in the inertial initialization (ours: the
  // median range from a 4 cm baseline was 10-30 % off in the simulator; see docs/frontend.md).
  double seed_log_scale_sigma = 0.3;
  // Seed the maps started after a loss too (ours: off). The rig is usually walking then, where the
  // points guessed at the median range pull the poses until they are dropped, while the gyro-aided
  // two-view has parallax at once and the merge brings the lost map's metric frame back (demo_dark:
  // APE 3D 0.21 m seeded against 0.03 m on seed 1).
  bool after_loss = false;
  // Ours: ranges measured in the frames of the last `pool_window_s` before a failed attempt join the
  // next attempt's (a corner found again within `pool_merge_px` of the same camera counts once, at its
  // newest range). On the Hilti rig's band a frame's own corners often fall just short of min_matches
  // (7-9 of 10 on some renders of a start at rest or turning in place, where the gyro-aided two-view then
  // waited 9-11 s for parallax); image noise lets other corners pass the NCC test in the next frames.
  // The band looks sideways of the cameras' axes, so a second of motion changes its ranges little; the
  // seed is a prior to the IMU anyway (seed_log_scale_sigma). 0: each frame on its own.
  double pool_window_s = 1.0;
  double pool_merge_px = 2.0;
  // Ours: seed only while the rig stands or turns in place: the standard deviation of the
  // accelerometer's magnitude over the last `still_window_s` at most `max_accel_stddev` (m/s^2; at rest
  // or turning 0.08-0.09 on the simulated Hilti rig, walking 0.3-1.1). Walking, the points guessed at
  // the median range pull the poses until the IMU measures the scale (its first scale came out
  // 0.29-1.58 times the seed's on the walking replays, 0.82-1.08 from rest or a turn), while the
  // gyro-aided two-view has parallax within frames. 0: seed in motion too.
  double max_accel_stddev = 0.3;
  double still_window_s = 0.3;

  // Keys: front_camera, back_camera, min_depth_m, max_depth_m, depth_hypotheses, patch_radius_px,
  // min_patch_stddev, min_ncc, min_ncc_margin, peak_separation_px, min_matches, band_corners,
  // band_corner_quality, band_corner_min_distance_px, band_corner_min_ncc, seed_log_scale_sigma,
  // after_loss, pool_window_s, pool_merge_px, max_accel_stddev, still_window_s; all optional.
  static CrossCameraSeedingParams fromConfig(const ConfigNode& node);
};

struct CrossCameraMatch {
  int front = 0;         // keypoint index in the searching camera
  double range_m = 0.0;  // distance from the searching camera's centre
  double ncc = 0.0;
};

struct CrossCameraMatches {
  std::vector<CrossCameraMatch> matches;
  std::size_t band_features = 0;  // features whose ray the other camera sees too
  double median_range_m = 0.0;    // 0 without matches
};

// The ranges of `features` (of the front or the back camera) found in the other camera's image, from
// that camera's centre; grey images of the two cameras, the features' own first.
CrossCameraMatches matchAcrossCameras(const CameraFeatures& front, const cv::Mat& front_image, const cv::Mat& back_image,
                                      const Rig& rig, const CrossCameraSeedingParams& params);

// Per rig camera: the pixels whose ray the other seeding camera sees too (at max_depth_m), with a whole
// patch about them in the camera's own mask; empty for the cameras that do not seed. The rig's
// geometry alone: computed once, from every pixel.
std::vector<cv::Mat> sharedBandMasks(const Rig& rig, const CrossCameraSeedingParams& params);
// Up to band_corners corners of `image` inside `band_mask`, as features of camera `camera` to search
// in the other camera: keypoints and bearings, no descriptors.
CameraFeatures bandCorners(const Rig& rig, int camera, const cv::Mat& image, const cv::Mat& band_mask,
                           const CrossCameraSeedingParams& params);

// A range measured across the cameras: the searching camera, the feature's or corner's pixel there,
// and the frame's time.
struct BandRange {
  int camera = 0;
  cv::Point2f pixel;
  double range_m = 0.0;
  double t = 0.0;
};

// `earlier` without the ranges within `merge_px` of a `fresh` one of the same camera (the same corner
// found again), then `fresh`.
std::vector<BandRange> mergeBandRanges(const std::vector<BandRange>& earlier, const std::vector<BandRange>& fresh,
                                       double merge_px);

struct SeededMapResult {
  bool success = false;
  std::string failure;
  KeyFrameId keyframe = 0;
  std::size_t matches = 0;         // of ORB features and band corners, the pooled earlier ones included
  std::size_t pooled = 0;          // of `matches`: ranges of earlier frames
  std::vector<BandRange> ranges;   // this frame's own, also on failure (for the caller's pool)
  std::size_t corner_matches = 0;  // of band corners
  std::size_t band_features = 0;   // ORB features and corners in the band
  std::size_t points = 0;
  double median_range_m = 0.0;
  std::vector<MapPointId> unmeasured;  // the points placed at the median range
};

// One keyframe at `T_world_imu` holding the matched points at their range and every other feature at
// the median range. `images`: the frame's grey images, index = rig camera. `band_masks`: a cache of
// sharedBandMasks for a caller that seeds more than once, filled the first time the band's corners
// are searched (null: computed each time they are). `earlier`: ranges of the caller's earlier frames
// (pool_window_s), merged with this frame's into the count and the median. On failure (fewer than
// min_matches, or fewer features than that to place) the map is left unchanged.
SeededMapResult seedMapFromOneFrame(Map& map, const RigFrame& frame, const std::vector<cv::Mat>& images, const Rig& rig,
                                    const SE3& T_world_imu, const CrossCameraSeedingParams& params,
                                    std::vector<cv::Mat>* band_masks = nullptr, const std::vector<BandRange>& earlier = {});

}  // namespace mvp
