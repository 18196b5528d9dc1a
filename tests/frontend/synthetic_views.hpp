#pragma once
// Synthetic features for matching, initialization and pose tests: a back-to-back fisheye rig (the demo
// rig's extrinsics, 800 x 800 Kannala-Brandt cameras whose image circle holds rays up to 100 degrees
// off-axis), points placed in every camera's field of view, their keypoints with pixel noise and
// descriptors a few bits away from the point's, plus distractor keypoints.
#include <random>

#include "core/camera/kannala_brandt.hpp"
#include "core/geometry/so3.hpp"
#include "core/rig.hpp"
#include "frontend/features/camera_features.hpp"
#include "frontend/map/map_point.hpp"

namespace mvp::test {

inline Rig syntheticRig() {
  const std::string dir = std::string(MVP_SOURCE_DIR) + "/configs/scenarios/demo_rig/";
  Rig rig = loadKalibrRig(dir + "imucam.yaml", dir + "imu.yaml");
  for (RigCamera& camera : rig.cameras) {
    camera.model = std::make_shared<KannalaBrandt>(800, 800, std::array<double, 4>{200.0, 200.0, 400.0, 400.0},
                                                   std::array<double, 4>{0.03, -0.015, 0.002, -0.0004});
    camera.valid_mask = cv::Mat();
  }
  return rig;
}

inline void randomDescriptor(std::mt19937& rng, unsigned char* out) {
  for (int i = 0; i < 32; ++i) out[i] = static_cast<unsigned char>(rng() & 0xFF);
}

// `bits` distinct random bits of the 256 flipped.
inline void flipBits(std::mt19937& rng, unsigned char* descriptor, int bits) {
  std::vector<int> order(256);
  for (int i = 0; i < 256; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  for (int i = 0; i < bits; ++i) descriptor[order[i] / 8] ^= static_cast<unsigned char>(1 << (order[i] % 8));
}

// A point seen by camera `camera` of the rig at T_world_imu, `incidence` radians off its axis.
inline Eigen::Vector3d pointInView(const Rig& rig, int camera, const SE3& T_world_imu, double incidence,
                                   double azimuth, double depth) {
  const Eigen::Vector3d ray(std::sin(incidence) * std::cos(azimuth), std::sin(incidence) * std::sin(azimuth),
                            std::cos(incidence));
  return T_world_imu * rig.camera(static_cast<std::size_t>(camera)).T_imu_cam * (depth * ray);
}

struct SyntheticCameraView {
  CameraFeatures features;
  std::vector<int> truth;  // truth[k]: the point keypoint k observes, -1 for a distractor
};

struct ViewOptions {
  double pixel_sigma = 0.5;
  int max_flipped_bits = 20;
  int distractors = 100;
  int max_level = 3;
};

// The keypoints of `points` (with their descriptors) as seen by `camera` at T_world_imu, plus distractors.
inline SyntheticCameraView observe(const Rig& rig, int camera, const SE3& T_world_imu,
                                   const std::vector<Eigen::Vector3d>& points, const std::vector<cv::Mat>& descriptors,
                                   std::mt19937& rng, const ViewOptions& options = {}) {
  const RigCamera& cam = rig.camera(static_cast<std::size_t>(camera));
  const SE3 T_cam_world = (T_world_imu * cam.T_imu_cam).inverse();
  std::normal_distribution<double> noise(0.0, options.pixel_sigma);
  std::uniform_int_distribution<int> flips(0, options.max_flipped_bits);
  std::uniform_int_distribution<int> level(0, options.max_level);
  SyntheticCameraView view;
  view.features.camera = camera;
  std::vector<cv::Mat> rows;
  const auto add = [&](const Eigen::Vector2d& uv, int point, const cv::Mat& descriptor) {
    Eigen::Vector3d bearing;
    if (!cam.model->unproject(uv, &bearing)) return;
    cv::KeyPoint kp(static_cast<float>(uv.x()), static_cast<float>(uv.y()), 31.f);
    kp.octave = level(rng);
    view.features.keypoints.push_back(kp);
    view.features.bearings.push_back(bearing);
    rows.push_back(descriptor);
    view.truth.push_back(point);
  };
  for (std::size_t j = 0; j < points.size(); ++j) {
    Eigen::Vector2d uv;
    if (!cam.model->project(T_cam_world * points[j], &uv)) continue;
    uv += Eigen::Vector2d(noise(rng), noise(rng));
    if (uv.x() < 0 || uv.y() < 0 || uv.x() >= cam.model->width() || uv.y() >= cam.model->height()) continue;
    cv::Mat d = descriptors[j].clone();
    flipBits(rng, d.ptr<unsigned char>(), flips(rng));
    add(uv, static_cast<int>(j), d);
  }
  std::uniform_real_distribution<double> u(0.0, cam.model->width()), v(0.0, cam.model->height());
  for (int i = 0; i < options.distractors; ++i) {
    cv::Mat d(1, 32, CV_8UC1);
    randomDescriptor(rng, d.ptr<unsigned char>());
    add(Eigen::Vector2d(u(rng), v(rng)), -1, d);
  }
  if (!rows.empty()) cv::vconcat(rows, view.features.descriptors);
  view.features.grid = FeatureGrid(cam.model->width(), cam.model->height(), 20.0, view.features.keypoints);
  return view;
}

// A map point at `position` with its own descriptor, seen from `camera_center` at pyramid level `level`.
inline MapPoint mapPointAt(const Eigen::Vector3d& position, const cv::Mat& descriptor,
                           const Eigen::Vector3d& camera_center, int level, const ScalePyramid& pyramid = {}) {
  MapPoint p;
  p.position = position;
  p.descriptor = descriptor;
  p.normal = (position - camera_center).normalized();
  p.max_distance = (position - camera_center).norm() * pyramid.scale(level);
  p.min_distance = p.max_distance / pyramid.scale(pyramid.levels - 1);
  return p;
}

}  // namespace mvp::test
