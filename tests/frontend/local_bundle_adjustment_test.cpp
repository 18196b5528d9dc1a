#include "frontend/mapping/local_bundle_adjustment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Five keyframes 25 cm apart, turning 8 degrees each; 150 points in each hemisphere of the first one,
// associated by ground truth in every keyframe and camera that sees them (0.1 px noise); 3 % of the
// observations moved 20 px (outliers).
struct Scene {
  Rig rig = test::syntheticRig();
  std::vector<SE3> poses;
  std::vector<Eigen::Vector3d> positions;
  Map map;
  std::vector<KeyFrameId> keyframes;
  std::map<MapPointId, int> truth;
  std::set<Observation> outliers;

  Scene() {
    std::mt19937 rng(9);
    const SE3 start(so3::exp(Eigen::Vector3d(0.02, 0.01, 0.3)), Eigen::Vector3d(0, 0, 1.4));
    for (int k = 0; k < 5; ++k) {
      poses.push_back(start * SE3(so3::exp(Eigen::Vector3d(0, 0, 8 * k * kDeg)), Eigen::Vector3d(0.25 * k, 0.02 * k, 0)));
    }
    std::uniform_real_distribution<double> inc(0.0, 95.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(2.0, 10.0),
        unit(0.0, 1.0);
    std::vector<cv::Mat> descriptors;
    for (int camera = 0; camera < 2; ++camera) {
      for (int i = 0; i < 150; ++i) {
        positions.push_back(test::pointInView(rig, camera, poses[0], inc(rng), az(rng), depth(rng)));
        descriptors.emplace_back(1, 32, CV_8UC1);
        test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
      }
    }
    test::ViewOptions options;
    options.distractors = 0;
    // Low noise, so that the test measures convergence rather than the depth noise of far points.
    options.pixel_sigma = 0.1;
    std::vector<std::vector<std::vector<int>>> seen;  // [keyframe][camera][keypoint] -> point
    for (const SE3& pose : poses) {
      KeyFrame kf;
      kf.T_world_imu = pose;
      seen.emplace_back();
      for (int camera = 0; camera < 2; ++camera) {
        test::SyntheticCameraView view = test::observe(rig, camera, pose, positions, descriptors, rng, options);
        seen.back().push_back(view.truth);
        kf.cameras.push_back(view.features);
      }
      if (!keyframes.empty()) kf.previous = keyframes.back();
      keyframes.push_back(map.addKeyFrame(kf));
    }
    std::map<int, MapPointId> id_of;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      for (int camera = 0; camera < 2; ++camera) {
        for (std::size_t i = 0; i < seen[k][camera].size(); ++i) {
          const int j = seen[k][camera][i];
          const Observation o{keyframes[k], camera, static_cast<int>(i)};
          if (unit(rng) < 0.03) {
            map.keyFrame(keyframes[k]).cameras[camera].keypoints[i].pt.x += 20.0f;
            outliers.insert(o);
          }
          const auto it = id_of.find(j);
          if (it == id_of.end()) {
            id_of[j] = map.addMapPoint(positions[j], o, rig);
            truth[id_of[j]] = j;
          } else {
            map.addObservation(it->second, o);
          }
        }
      }
    }
  }
};

TEST(LocalBundleAdjustment, RecoversPerturbedPosesAndPointsAndRemovesOutlierObservations) {
  Scene s;
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::vector<KeyFrameId> window(s.keyframes.begin() + 2, s.keyframes.end());
  for (const KeyFrameId id : window) {
    KeyFrame& kf = s.map.keyFrame(id);
    kf.T_world_imu = kf.T_world_imu * SE3::exp((Vector6d() << 0.005 * n(rng), 0.005 * n(rng), 0.005 * n(rng),
                                                0.02 * n(rng), 0.02 * n(rng), 0.02 * n(rng)).finished());
  }
  for (const auto& [id, j] : s.truth) s.map.mapPoint(id).position += 0.05 * Eigen::Vector3d(n(rng), n(rng), n(rng));
  // Median point error over the points the window observes (only those are optimized).
  const auto medianPointError = [&] {
    std::vector<double> errors;
    for (const auto& [id, point] : s.map.mapPoints()) {
      const bool in_window = std::any_of(point.observations.begin(), point.observations.end(),
                                         [&](const Observation& o) { return o.keyframe >= window.front(); });
      if (in_window) errors.push_back((point.position - s.positions[s.truth.at(id)]).norm());
    }
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    return errors[errors.size() / 2];
  };
  const double error_before = medianPointError();

  const LocalBundleAdjustmentSummary summary = localBundleAdjustment(s.map, window, s.rig, {});
  EXPECT_EQ(summary.keyframes_optimized, 3u);
  EXPECT_EQ(summary.keyframes_fixed, 2u);  // the first two keyframes observe the window's points
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  for (std::size_t k = 2; k < s.keyframes.size(); ++k) {
    const SE3& estimate = s.map.keyFrame(s.keyframes[k]).T_world_imu;
    EXPECT_LT((estimate.translation() - s.poses[k].translation()).norm(), 0.005) << "keyframe " << k;
    const double rotation_error = so3::log(Eigen::Matrix3d(estimate.rotation().transpose() * s.poses[k].rotation())).norm() / kDeg;
    EXPECT_LT(rotation_error, 0.05);
  }
  const double error_after = medianPointError();
  RecordProperty("median_point_error_before_m", std::to_string(error_before));
  RecordProperty("median_point_error_after_m", std::to_string(error_after));
  // Far points keep a depth uncertainty of about 2 cm at this noise; the 5 cm start error mostly goes.
  EXPECT_LT(error_after, 0.4 * error_before);
  // The outliers' observations are gone, nearly all inliers stay.
  std::size_t outliers_left = 0;
  for (const auto& [id, point] : s.map.mapPoints()) {
    for (const Observation& o : point.observations) outliers_left += s.outliers.count(o);
  }
  EXPECT_LE(outliers_left, s.outliers.size() / 10);
  EXPECT_LT(summary.observations_removed, s.outliers.size() + summary.observations / 50);
}

// The mapping thread's mode: the BA takes the map's locks itself (so the caller must not hold them), and
// a solve the map moved under is dropped rather than written back.
TEST(LocalBundleAdjustment, AnUnlockedSolveWritesBackOnlyWhileTheMapStayedPut) {
  for (const bool moved : {false, true}) {
    Scene s;
    const std::vector<KeyFrameId> window(s.keyframes.begin() + 2, s.keyframes.end());
    KeyFrame& kf = s.map.keyFrame(window.back());
    kf.T_world_imu = kf.T_world_imu * SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.03, -0.02, 0.01));
    const SE3 perturbed = kf.T_world_imu;
    bool asked = false;
    const UnlockedSolve unlocked{[&] {
      // Asked under the unique lock: another writer cannot hold it now.
      EXPECT_FALSE(s.map.mutex().try_lock_shared());
      asked = true;
      return !moved;
    }, nullptr};
    const LocalBundleAdjustmentSummary summary = localBundleAdjustment(s.map, window, s.rig, {}, &unlocked);
    EXPECT_TRUE(asked);
    EXPECT_EQ(summary.discarded, moved);
    const double error = (s.map.keyFrame(window.back()).T_world_imu.translation() - s.poses.back().translation()).norm();
    if (moved) {
      EXPECT_TRUE(s.map.keyFrame(window.back()).T_world_imu.translation().isApprox(perturbed.translation()));
    } else {
      EXPECT_LT(error, 0.005);
    }
    // The locks are released afterwards.
    EXPECT_TRUE(s.map.mutex().try_lock());
    s.map.mutex().unlock();
  }
}

TEST(LocalBundleAdjustment, NeedsSomethingToHoldTheGauge) {
  Map map;
  const Rig rig = test::syntheticRig();
  KeyFrame kf;
  kf.cameras.resize(2);
  const KeyFrameId only = map.addKeyFrame(kf);
  EXPECT_THROW(localBundleAdjustment(map, {only}, rig, {}), Error);
  EXPECT_THROW(localBundleAdjustment(map, {only + 1}, rig, {}), Error);
  const LocalBundleAdjustmentParams p =
      LocalBundleAdjustmentParams::fromConfig(Config::fromString("{max_iterations: 5}", "t").root());
  EXPECT_EQ(p.max_iterations, 5);
}

}  // namespace
}  // namespace mvp
