#include "frontend/initialization/cross_camera_seeding.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/median.hpp"
#include "frontend/matching/projection_matcher.hpp"

namespace mvp {
namespace {

// Bilinear grey value; false outside the image or the camera's mask.
bool sample(const RigCamera& camera, const cv::Mat& image, const Eigen::Vector2d& uv, double* value) {
  const double x = uv.x(), y = uv.y();
  const int u = static_cast<int>(std::floor(x)), v = static_cast<int>(std::floor(y));
  if (u < 0 || v < 0 || u + 1 >= image.cols || v + 1 >= image.rows) return false;
  if (!camera.valid_mask.empty() && (camera.valid_mask.at<unsigned char>(v, u) == 0 ||
                                     camera.valid_mask.at<unsigned char>(v + 1, u + 1) == 0)) {
    return false;
  }
  const double a = x - u, b = y - v;
  const auto at = [&](int r, int c) { return static_cast<double>(image.at<unsigned char>(r, c)); };
  *value = (1 - b) * ((1 - a) * at(v, u) + a * at(v, u + 1)) + b * ((1 - a) * at(v + 1, u) + a * at(v + 1, u + 1));
  return true;
}

double normalizedCrossCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double mean_a = 0, mean_b = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    mean_a += a[i];
    mean_b += b[i];
  }
  mean_a /= n;
  mean_b /= n;
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - mean_a) * (b[i] - mean_b);
    aa += (a[i] - mean_a) * (a[i] - mean_a);
    bb += (b[i] - mean_b) * (b[i] - mean_b);
  }
  return aa > 0.0 && bb > 0.0 ? ab / std::sqrt(aa * bb) : -1.0;
}

double standardDeviation(const std::vector<double>& values) {
  double mean = 0, squares = 0;
  for (const double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  for (const double v : values) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / static_cast<double>(values.size()));
}

}  // namespace

CrossCameraSeedingParams CrossCameraSeedingParams::fromConfig(const ConfigNode& node) {
  CrossCameraSeedingParams p;
  p.front_camera = node.getInRange<int>("front_camera", p.front_camera, 0, 16);
  p.back_camera = node.getInRange<int>("back_camera", p.back_camera, 0, 16);
  if (p.front_camera == p.back_camera) node.fail("back_camera", "must differ from front_camera");
  p.min_depth_m = node.getInRange<double>("min_depth_m", p.min_depth_m, 0.01, 100.0);
  p.max_depth_m = node.getInRange<double>("max_depth_m", p.max_depth_m, 0.1, 1e4);
  if (p.max_depth_m <= p.min_depth_m) node.fail("max_depth_m", "must exceed min_depth_m");
  p.depth_hypotheses = node.getInRange<int>("depth_hypotheses", p.depth_hypotheses, 3, 10000);
  p.patch_radius_px = node.getInRange<int>("patch_radius_px", p.patch_radius_px, 1, 20);
  p.min_patch_stddev = node.getInRange<double>("min_patch_stddev", p.min_patch_stddev, 0.0, 255.0);
  p.min_ncc = node.getInRange<double>("min_ncc", p.min_ncc, -1.0, 1.0);
  p.min_ncc_margin = node.getInRange<double>("min_ncc_margin", p.min_ncc_margin, 0.0, 2.0);
  p.peak_separation_px = node.getInRange<double>("peak_separation_px", p.peak_separation_px, 0.0, 100.0);
  p.min_matches = node.getInRange<int>("min_matches", p.min_matches, 1, 100000);
  p.band_corners = node.getInRange<int>("band_corners", p.band_corners, 0, 100000);
  p.band_corner_quality = node.getInRange<double>("band_corner_quality", p.band_corner_quality, 1e-6, 1.0);
  p.band_corner_min_distance_px = node.getInRange<double>("band_corner_min_distance_px", p.band_corner_min_distance_px, 0.0, 1000.0);
  p.band_corner_min_ncc = node.getInRange<double>("band_corner_min_ncc", p.band_corner_min_ncc, -1.0, 1.0);
  p.seed_log_scale_sigma = node.getInRange<double>("seed_log_scale_sigma", p.seed_log_scale_sigma, 1e-3, 10.0);
  p.after_loss = node.get<bool>("after_loss", p.after_loss);
  p.pool_window_s = node.getInRange<double>("pool_window_s", p.pool_window_s, 0.0, 60.0);
  p.pool_merge_px = node.getInRange<double>("pool_merge_px", p.pool_merge_px, 0.0, 100.0);
  p.max_accel_stddev = node.getInRange<double>("max_accel_stddev", p.max_accel_stddev, 0.0, 100.0);
  p.still_window_s = node.getInRange<double>("still_window_s", p.still_window_s, 0.01, 10.0);
  return p;
}

std::vector<BandRange> mergeBandRanges(const std::vector<BandRange>& earlier, const std::vector<BandRange>& fresh,
                                       double merge_px) {
  std::vector<BandRange> merged;
  for (const BandRange& old : earlier) {
    const bool found_again = std::any_of(fresh.begin(), fresh.end(), [&](const BandRange& f) {
      return f.camera == old.camera && cv::norm(f.pixel - old.pixel) <= merge_px;
    });
    if (!found_again) merged.push_back(old);
  }
  merged.insert(merged.end(), fresh.begin(), fresh.end());
  return merged;
}

CrossCameraMatches matchAcrossCameras(const CameraFeatures& front, const cv::Mat& front_image, const cv::Mat& back_image,
                                      const Rig& rig, const CrossCameraSeedingParams& params) {
  const RigCamera& front_camera = rig.camera(static_cast<std::size_t>(front.camera));
  const RigCamera& back_camera =
      rig.camera(static_cast<std::size_t>(front.camera == params.front_camera ? params.back_camera : params.front_camera));
  if (front_image.type() != CV_8UC1 || back_image.type() != CV_8UC1) {
    throw Error("cross-camera seeding", "", "needs 8-bit grey images of both cameras");
  }
  const SE3 T_back_front = back_camera.T_imu_cam.inverse() * front_camera.T_imu_cam;
  const int K = params.depth_hypotheses;
  const double step = std::log(params.max_depth_m / params.min_depth_m) / (K - 1);
  const int R = params.patch_radius_px;

  CrossCameraMatches result;
  std::vector<double> front_patch, back_patch;
  std::vector<Eigen::Vector3d> rays;
  for (std::size_t i = 0; i < front.size(); ++i) {
    // The back camera must see the ray far away at least; near depths may leave its image.
    Eigen::Vector2d uv_far;
    if (!projectIntoCamera(back_camera, T_back_front, params.max_depth_m * front.bearings[i], &uv_far)) continue;
    ++result.band_features;
    front_patch.clear();
    rays.clear();
    const cv::Point2f& centre = front.keypoints[i].pt;
    for (int dv = -R; dv <= R; ++dv) {
      for (int du = -R; du <= R; ++du) {
        const Eigen::Vector2d uv(centre.x + du, centre.y + dv);
        double value;
        Eigen::Vector3d ray;
        if (!sample(front_camera, front_image, uv, &value) || !front_camera.model->unproject(uv, &ray)) break;
        front_patch.push_back(value);
        rays.push_back(ray.normalized());
      }
    }
    const std::size_t patch_size = static_cast<std::size_t>((2 * R + 1) * (2 * R + 1));
    if (front_patch.size() != patch_size || standardDeviation(front_patch) < params.min_patch_stddev) continue;

    std::vector<double> scores(static_cast<std::size_t>(K), -2.0);
    std::vector<Eigen::Vector2d> centres(static_cast<std::size_t>(K), Eigen::Vector2d::Zero());
    for (int k = 0; k < K; ++k) {
      const double depth = params.min_depth_m * std::exp(step * k);
      back_patch.clear();
      for (const Eigen::Vector3d& ray : rays) {
        Eigen::Vector2d uv;
        double value;
        if (!back_camera.model->project(T_back_front * (depth * ray), &uv) || !sample(back_camera, back_image, uv, &value)) break;
        back_patch.push_back(value);
      }
      if (back_patch.size() != patch_size) continue;
      back_camera.model->project(T_back_front * (depth * front.bearings[i]), &centres[static_cast<std::size_t>(k)]);
      scores[static_cast<std::size_t>(k)] = normalizedCrossCorrelation(front_patch, back_patch);
    }
    const int best = static_cast<int>(std::max_element(scores.begin(), scores.end()) - scores.begin());
    const double peak = scores[static_cast<std::size_t>(best)];
    // The ends of the searched range do not bound a peak: the true depth may lie beyond them.
    if (peak < params.min_ncc || best == 0 || best == K - 1 || scores[static_cast<std::size_t>(best - 1)] < -1.0) continue;
    double elsewhere = -1.0;
    for (int k = 0; k < K; ++k) {
      if ((centres[static_cast<std::size_t>(k)] - centres[static_cast<std::size_t>(best)]).norm() > params.peak_separation_px) {
        elsewhere = std::max(elsewhere, scores[static_cast<std::size_t>(k)]);
      }
    }
    if (peak - elsewhere < params.min_ncc_margin) continue;
    const double before = scores[static_cast<std::size_t>(best - 1)], after = scores[static_cast<std::size_t>(best + 1)];
    const double curvature = before - 2.0 * peak + after;
    const double offset = curvature < 0.0 ? std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5) : 0.0;
    result.matches.push_back({static_cast<int>(i), params.min_depth_m * std::exp(step * (best + offset)), peak});
  }
  if (!result.matches.empty()) {
    std::vector<double> ranges;
    for (const CrossCameraMatch& m : result.matches) ranges.push_back(m.range_m);
    result.median_range_m = upperMedian(std::move(ranges));
  }
  return result;
}

std::vector<cv::Mat> sharedBandMasks(const Rig& rig, const CrossCameraSeedingParams& params) {
  std::vector<cv::Mat> masks(rig.cameras.size());
  for (const auto& [self, other] :
       {std::pair{params.front_camera, params.back_camera}, std::pair{params.back_camera, params.front_camera}}) {
    const RigCamera& camera = rig.camera(static_cast<std::size_t>(self));
    const RigCamera& seen_by = rig.camera(static_cast<std::size_t>(other));
    const SE3 T_other_self = seen_by.T_imu_cam.inverse() * camera.T_imu_cam;
    const int width = camera.model->width(), height = camera.model->height();
    // A patch about the corner must lie inside the camera's own mask (the matcher samples all of it).
    cv::Mat own = camera.valid_mask.empty() ? cv::Mat(height, width, CV_8UC1, cv::Scalar(255)) : camera.valid_mask.clone();
    const int margin = params.patch_radius_px + 1;
    cv::rectangle(own, {0, 0}, {width - 1, height - 1}, cv::Scalar(0), margin);
    cv::erode(own, own, cv::getStructuringElement(cv::MORPH_RECT, {2 * margin + 1, 2 * margin + 1}));
    cv::Mat band(height, width, CV_8UC1, cv::Scalar(0));
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        Eigen::Vector3d ray;
        Eigen::Vector2d uv;
        if (own.at<unsigned char>(v, u) == 0 || !camera.model->unproject(Eigen::Vector2d(u, v), &ray)) continue;
        if (projectIntoCamera(seen_by, T_other_self, params.max_depth_m * ray.normalized(), &uv)) band.at<unsigned char>(v, u) = 255;
      }
    }
    masks[static_cast<std::size_t>(self)] = band;
  }
  return masks;
}

CameraFeatures bandCorners(const Rig& rig, int camera, const cv::Mat& image, const cv::Mat& band_mask,
                           const CrossCameraSeedingParams& params) {
  CameraFeatures corners;
  corners.camera = camera;
  if (params.band_corners == 0 || band_mask.empty() || cv::countNonZero(band_mask) == 0) return corners;
  std::vector<cv::Point2f> found;
  cv::goodFeaturesToTrack(image, found, params.band_corners, params.band_corner_quality, params.band_corner_min_distance_px,
                          band_mask, 3);
  const CameraModel& model = *rig.camera(static_cast<std::size_t>(camera)).model;
  for (const cv::Point2f& p : found) {
    Eigen::Vector3d ray;
    if (!model.unproject(Eigen::Vector2d(p.x, p.y), &ray)) continue;
    corners.keypoints.emplace_back(p, 1.0f);
    corners.bearings.push_back(ray.normalized());
  }
  return corners;
}

SeededMapResult seedMapFromOneFrame(Map& map, const RigFrame& frame, const std::vector<cv::Mat>& images, const Rig& rig,
                                    const SE3& T_world_imu, const CrossCameraSeedingParams& params,
                                    std::vector<cv::Mat>* band_masks, const std::vector<BandRange>& earlier) {
  const std::size_t front = static_cast<std::size_t>(params.front_camera);
  const std::size_t back = static_cast<std::size_t>(params.back_camera);
  const std::size_t needed = std::max(front, back);
  if (needed >= rig.cameras.size() || needed >= frame.cameras.size() || needed >= images.size()) {
    throw Error("cross-camera seeding", "", "the rig, the frame or its images have no camera " + std::to_string(needed));
  }
  SeededMapResult result;
  if (images[front].empty() || images[back].empty()) {
    result.failure = "no image of camera " + std::to_string(images[front].empty() ? front : back);
    return result;
  }
  if (images[front].type() != CV_8UC1 || images[back].type() != CV_8UC1) {
    result.failure = "the patch search needs 8-bit grey images";
    return result;
  }
  std::size_t features = 0;
  for (const CameraFeatures& camera : frame.cameras) features += camera.size();
  if (features < static_cast<std::size_t>(params.min_matches)) {  // the band's corners are no map to track
    result.failure = "only " + std::to_string(features) + " features to place";
    return result;
  }
  // Both ways: the band's features of either camera are searched in the other.
  const CrossCameraMatches from_front = matchAcrossCameras(frame.cameras[front], images[front], images[back], rig, params);
  const CrossCameraMatches from_back = matchAcrossCameras(frame.cameras[back], images[back], images[front], rig, params);
  // Too few: the corners of the band itself, for their ranges only.
  std::vector<CrossCameraMatches> from_corners;
  std::vector<CameraFeatures> corner_features;
  const std::size_t feature_matches = from_front.matches.size() + from_back.matches.size();
  if (params.band_corners > 0 && feature_matches < static_cast<std::size_t>(params.min_matches)) {
    std::vector<cv::Mat> own_masks;
    std::vector<cv::Mat>& masks = band_masks ? *band_masks : own_masks;
    if (masks.empty()) masks = sharedBandMasks(rig, params);
    CrossCameraSeedingParams corner_params = params;
    corner_params.min_ncc = params.band_corner_min_ncc;
    for (const auto& [self, other] : {std::pair{front, back}, std::pair{back, front}}) {
      corner_features.push_back(bandCorners(rig, static_cast<int>(self), images[self], masks.at(self), params));
      from_corners.push_back(matchAcrossCameras(corner_features.back(), images[self], images[other], rig, corner_params));
      result.corner_matches += from_corners.back().matches.size();
    }
  }
  const auto collect = [&](const CrossCameraMatches& found, const CameraFeatures& searched) {
    for (const CrossCameraMatch& m : found.matches) {
      result.ranges.push_back({searched.camera, searched.keypoints[static_cast<std::size_t>(m.front)].pt, m.range_m, frame.t});
    }
    result.band_features += found.band_features;
  };
  collect(from_front, frame.cameras[front]);
  collect(from_back, frame.cameras[back]);
  for (std::size_t i = 0; i < from_corners.size(); ++i) collect(from_corners[i], corner_features[i]);
  const std::vector<BandRange> pooled = mergeBandRanges(earlier, result.ranges, params.pool_merge_px);
  std::vector<double> ranges;
  for (const BandRange& r : pooled) ranges.push_back(r.range_m);
  result.matches = ranges.size();
  result.pooled = pooled.size() - result.ranges.size();
  if (ranges.size() < static_cast<std::size_t>(params.min_matches)) {
    result.failure = std::to_string(ranges.size()) + " cross-camera matches (" + std::to_string(result.pooled) +
                     " of earlier frames) of " + std::to_string(result.band_features) + " features in the shared band";
    if (!ranges.empty()) result.failure += " (median range " + std::to_string(upperMedian(ranges)) + " m)";
    return result;
  }
  result.median_range_m = upperMedian(std::move(ranges));

  KeyFrame keyframe;
  keyframe.t = frame.t;
  keyframe.T_world_imu = T_world_imu;
  keyframe.cameras = frame.cameras;
  result.keyframe = map.addKeyFrame(std::move(keyframe));
  // range[c][k]: the measured range, or none (the median then).
  std::vector<std::vector<std::optional<double>>> range(frame.cameras.size());
  for (std::size_t c = 0; c < frame.cameras.size(); ++c) range[c].resize(frame.cameras[c].size());
  for (const CrossCameraMatch& m : from_front.matches) range[front][static_cast<std::size_t>(m.front)] = m.range_m;
  for (const CrossCameraMatch& m : from_back.matches) range[back][static_cast<std::size_t>(m.front)] = m.range_m;
  for (std::size_t c = 0; c < frame.cameras.size(); ++c) {
    const SE3 T_world_cam = T_world_imu * rig.cameras[c].T_imu_cam;
    for (std::size_t k = 0; k < frame.cameras[c].size(); ++k) {
      const double r = range[c][k].value_or(result.median_range_m);
      const MapPointId id = map.addMapPoint(T_world_cam * (r * frame.cameras[c].bearings[k]),
                                            {result.keyframe, static_cast<int>(c), static_cast<int>(k)}, rig);
      map.updateDescriptor(id);
      map.updateNormalAndDistances(id, rig);
      ++result.points;
      if (!range[c][k]) result.unmeasured.push_back(id);
    }
  }
  result.success = true;
  return result;
}

}  // namespace mvp
