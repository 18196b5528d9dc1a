#include "frontend/mapping/keyframe_culling.hpp"

#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include "core/geometry/so3.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// `count` keyframes 0.2 s and 5 cm apart along a wall of 150 points every one of them sees with camera 0,
// chained by their IMU links. Keyframe `distinct` also sees 60 points of its own (shared with one other
// keyframe only): it is not redundant.
struct Scene {
  Rig rig = test::syntheticRig();
  Map map;
  std::vector<KeyFrameId> keyframes;
  KeyFrameId distinct_id = 0;

  Scene(int count, int distinct) {
    std::mt19937 rng(5);
    const SE3 start(so3::exp(Eigen::Vector3d(0.0, 0.0, 0.2)), Eigen::Vector3d(0, 0, 1.4));
    std::uniform_real_distribution<double> inc(0.0, 60.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(3.0, 6.0);
    std::vector<Eigen::Vector3d> positions;
    std::vector<cv::Mat> descriptors;
    for (int i = 0; i < 210; ++i) {
      positions.push_back(test::pointInView(rig, 0, start, inc(rng), az(rng), depth(rng)));
      descriptors.emplace_back(1, 32, CV_8UC1);
      test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
    }
    test::ViewOptions options;
    options.max_level = 0;
    options.distractors = 0;
    std::vector<std::vector<int>> truths;
    for (int k = 0; k < count; ++k) {
      KeyFrame kf;
      kf.t = 0.2 * k;
      kf.T_world_imu = start * SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05 * k, 0.0, 0.0));
      const test::SyntheticCameraView view = test::observe(rig, 0, kf.T_world_imu, positions, descriptors, rng, options);
      kf.cameras = {view.features, CameraFeatures{}};
      kf.cameras[1].camera = 1;
      if (!keyframes.empty()) {
        kf.previous = keyframes.back();
        auto imu = std::make_shared<ImuPreintegrator>(PreintegrationParams::fromNoise(rig.imu), ImuBias());
        for (int s = 0; s < 200; ++s) imu->integrate(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.81), 0.001);
        kf.preintegration = imu;
      }
      keyframes.push_back(map.addKeyFrame(kf));
      truths.push_back(view.truth);
    }
    distinct_id = keyframes[static_cast<std::size_t>(distinct)];
    for (int j = 0; j < 210; ++j) {
      std::optional<MapPointId> point;
      for (std::size_t k = 0; k < keyframes.size(); ++k) {
        // Points 150.. are seen only by `distinct` and the keyframe after it.
        if (j >= 150 && keyframes[k] != distinct_id && keyframes[k] != distinct_id + 1) continue;
        const auto it = std::find(truths[k].begin(), truths[k].end(), j);
        if (it == truths[k].end()) continue;
        const Observation o{keyframes[k], 0, static_cast<int>(it - truths[k].begin())};
        if (!point) {
          point = map.addMapPoint(positions[static_cast<std::size_t>(j)], o, rig);
        } else {
          map.addObservation(*point, o);
        }
      }
    }
  }
};

TEST(KeyFrameCulling, CullsRedundantKeyFramesAndKeepsTheChainWhole) {
  Scene s(30, 12);
  const double span = s.map.keyFrames().rbegin()->second.t - s.map.keyFrames().begin()->second.t;
  std::map<KeyFrameId, KeyFrameId> followed;
  const std::vector<KeyFrameId> culled =
      cullRedundantKeyFrames(s.map, s.keyframes.back(), {true, true}, {}, [&](KeyFrameId culled_id, KeyFrameId previous) {
        EXPECT_TRUE(s.map.hasKeyFrame(previous));
        followed[culled_id] = previous;
      });
  RecordProperty("culled", std::to_string(culled.size()));
  EXPECT_GE(culled.size(), 8u);
  EXPECT_EQ(followed.size(), culled.size());
  // The first keyframe, the two newest and the one with points of its own stay.
  for (const KeyFrameId kept : {s.keyframes.front(), s.keyframes.back(), s.keyframes[28], s.distinct_id}) {
    EXPECT_TRUE(s.map.hasKeyFrame(kept)) << kept;
  }
  // The IMU chain still spans the whole run, each link as long as the time it covers, none over 3 s.
  double chained = 0.0;
  for (const auto& [id, kf] : s.map.keyFrames()) {
    if (!kf.previous) continue;
    ASSERT_TRUE(s.map.hasKeyFrame(*kf.previous));
    const double link = kf.t - s.map.keyFrame(*kf.previous).t;
    EXPECT_NEAR(kf.preintegration->result().dt, link, 1e-9) << id;
    EXPECT_LT(link, 3.0);
    chained += link;
  }
  EXPECT_NEAR(chained, span, 1e-9);
}

TEST(KeyFrameCulling, BeforeTheImuOnlyShortLinksAndNothingInSmallMaps) {
  Scene small(21, 5);
  EXPECT_TRUE(cullRedundantKeyFrames(small.map, small.keyframes.back(), {true, true}, {}).empty());

  Scene s(30, 12);
  cullRedundantKeyFrames(s.map, s.keyframes.back(), {false, false}, {});
  for (const auto& [id, kf] : s.map.keyFrames()) {
    if (!kf.previous) continue;
    EXPECT_LT(kf.t - s.map.keyFrame(*kf.previous).t, 0.5 + 1e-9) << id;
  }
  EXPECT_LT(s.map.keyFrames().size(), 30u);
}

// 71 % of keyframe 3's points are seen by every keyframe: redundant at a 0.5 ratio, not at ORB-SLAM3's 0.9.
TEST(KeyFrameCulling, TheRedundancyRatioDecidesForAKeyFrameWithPointsOfItsOwn) {
  for (const double ratio : {0.9, 0.5}) {
    Scene s(30, 3);
    KeyFrameCullingParams params;
    params.redundant_ratio = ratio;
    cullRedundantKeyFrames(s.map, s.keyframes.back(), {true, true}, params);
    EXPECT_EQ(s.map.hasKeyFrame(s.distinct_id), ratio > 0.7) << ratio;
  }
}

}  // namespace
}  // namespace mvp
