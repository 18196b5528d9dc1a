#pragma once
// A map made by cam0 of one keyframe of the synthetic rig, and frames of both cameras at any pose: the
// scene of the local-map tracking and relocalization tests.
#include <numbers>
#include <random>

#include "frontend/map/map.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp::test {

// A map made by cam0 of one keyframe: 300 points up to 95 degrees off its axis, 2 to 10 m away.
struct OneKeyFrameMap {
  Rig rig = syntheticRig();
  SE3 T_world_kf = SE3(so3::exp(Eigen::Vector3d(0.02, -0.03, 0.4)), Eigen::Vector3d(2.0, 1.0, 1.4));
  std::vector<Eigen::Vector3d> positions;
  std::vector<cv::Mat> descriptors;
  Map map;
  std::vector<MapPointId> ids;
  std::mt19937 rng{5};
  ViewOptions options;

  OneKeyFrameMap() {
    options.max_level = 0;
    std::uniform_real_distribution<double> inc(0.0, 95.0 * (std::numbers::pi / 180.0)), az(-std::numbers::pi, std::numbers::pi), depth(2.0, 10.0);
    for (int i = 0; i < 300; ++i) {
      positions.push_back(pointInView(rig, 0, T_world_kf, inc(rng), az(rng), depth(rng)));
      descriptors.emplace_back(1, 32, CV_8UC1);
      randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
    }
    const SyntheticCameraView view = observe(rig, 0, T_world_kf, positions, descriptors, rng, options);
    KeyFrame kf;
    kf.T_world_imu = T_world_kf;
    kf.cameras = {view.features, CameraFeatures{}};
    kf.cameras[1].camera = 1;
    const KeyFrameId id = map.addKeyFrame(kf);
    for (std::size_t k = 0; k < view.truth.size(); ++k) {
      if (view.truth[k] >= 0) ids.push_back(map.addMapPoint(positions[view.truth[k]], {id, 0, static_cast<int>(k)}, rig));
    }
  }

  std::vector<CameraFeatures> frameAt(const SE3& T_world_imu) {
    return {observe(rig, 0, T_world_imu, positions, descriptors, rng, options).features,
            observe(rig, 1, T_world_imu, positions, descriptors, rng, options).features};
  }
};

}  // namespace mvp::test
