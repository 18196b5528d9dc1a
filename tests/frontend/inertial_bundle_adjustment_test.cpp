// localInertialBundleAdjustment: keyframes every 0.25 s along the analytic trajectory of
// tests/backend/synthetic_vi_scene.hpp, observing points of its room in both cameras, linked by the exact
// IMU; the window's states start perturbed and come back.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "core/error.hpp"
#include "frontend/mapping/local_bundle_adjustment.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr int kKeyFrames = 12;
constexpr double kStep = 0.25;

struct Scene {
  Rig rig = test::syntheticRig();
  ImuBias bias;
  Map map;
  std::vector<KeyFrameId> keyframes;
  std::vector<test::BodyState> truth;

  Scene() {
    bias.gyro = Eigen::Vector3d(0.003, -0.002, 0.001);
    bias.accel = Eigen::Vector3d(0.05, -0.03, 0.04);
    PreintegrationParams imu;
    imu.gyro_noise_density = 1e-4;
    imu.accel_noise_density = 1e-3;
    imu.gyro_random_walk = 1e-5;
    imu.accel_random_walk = 1e-4;
    std::mt19937 rng(4);
    const std::vector<Eigen::Vector3d> points = test::roomPoints(600, rng);
    std::vector<cv::Mat> descriptors;
    for (std::size_t i = 0; i < points.size(); ++i) {
      descriptors.emplace_back(1, 32, CV_8UC1);
      test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
    }
    test::ViewOptions options;
    options.distractors = 0;
    options.pixel_sigma = 0.3;
    std::map<int, MapPointId> id_of;
    for (int k = 0; k < kKeyFrames; ++k) {
      const double t = 1.0 + kStep * k;
      truth.push_back(test::bodyStateAt(t));
      KeyFrame kf;
      kf.t = t;
      kf.T_world_imu = truth.back().T_world_body;
      kf.velocity = truth.back().velocity;
      kf.bias = bias;
      std::vector<std::vector<int>> seen;
      for (int camera = 0; camera < 2; ++camera) {
        test::SyntheticCameraView view = test::observe(rig, camera, kf.T_world_imu, points, descriptors, rng, options);
        seen.push_back(view.truth);
        kf.cameras.push_back(view.features);
      }
      if (k > 0) {
        kf.previous = keyframes.back();
        kf.preintegration = std::make_shared<ImuPreintegrator>(imu, bias);
        kf.preintegration->integrateSamples(test::imuSamples(t - kStep, t, 1000.0, bias), t - kStep, t);
      }
      keyframes.push_back(map.addKeyFrame(kf));
      for (int camera = 0; camera < 2; ++camera) {
        for (std::size_t i = 0; i < seen[camera].size(); ++i) {
          const Observation o{keyframes.back(), camera, static_cast<int>(i)};
          const auto it = id_of.find(seen[camera][i]);
          if (it == id_of.end()) {
            id_of[seen[camera][i]] = map.addMapPoint(points[seen[camera][i]], o, rig);
          } else {
            map.addObservation(it->second, o);
          }
        }
      }
    }
  }
};

TEST(LocalInertialBundleAdjustment, RecoversPosesVelocitiesAndBiasesOfTheWindow) {
  Scene s;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::vector<KeyFrameId> window(s.keyframes.end() - 6, s.keyframes.end());
  for (const KeyFrameId id : window) {
    KeyFrame& kf = s.map.keyFrame(id);
    kf.T_world_imu = kf.T_world_imu * SE3::exp((Vector6d() << 0.005 * n(rng), 0.005 * n(rng), 0.005 * n(rng),
                                                0.05 * n(rng), 0.05 * n(rng), 0.05 * n(rng)).finished());
    kf.velocity += 0.1 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    kf.bias.accel += Eigen::Vector3d(0.03, -0.02, 0.02);
  }
  LocalBundleAdjustmentParams params;
  params.max_iterations = 30;
  const LocalBundleAdjustmentSummary summary = localInertialBundleAdjustment(s.map, window, s.rig, params);
  EXPECT_EQ(summary.inertial_factors, 6u);  // five inside the window and one to the fixed keyframe before
  EXPECT_EQ(summary.keyframes_optimized, 6u);
  EXPECT_LT(summary.final_cost, 1e-3 * summary.initial_cost);
  for (std::size_t k = s.keyframes.size() - 6; k < s.keyframes.size(); ++k) {
    const KeyFrame& kf = s.map.keyFrame(s.keyframes[k]);
    EXPECT_LT((kf.T_world_imu.translation() - s.truth[k].T_world_body.translation()).norm(), 0.005) << "keyframe " << k;
    EXPECT_LT((kf.velocity - s.truth[k].velocity).norm(), 0.01) << "keyframe " << k;
    EXPECT_LT((kf.bias.accel - s.bias.accel).norm(), 0.02) << "keyframe " << k;
  }
  // The keyframe before the window is held.
  const KeyFrame& before = s.map.keyFrame(s.keyframes[s.keyframes.size() - 7]);
  EXPECT_LT((before.T_world_imu.translation() - s.truth[s.keyframes.size() - 7].T_world_body.translation()).norm(), 1e-9);
}

TEST(LocalInertialBundleAdjustment, TheWholeChainHoldsItsFirstPoseAndAPriorOnItsBias) {
  Scene s;
  for (std::size_t k = 1; k < s.keyframes.size(); ++k) {
    s.map.keyFrame(s.keyframes[k]).velocity += Eigen::Vector3d(0.05, -0.05, 0.02);
  }
  const LocalBundleAdjustmentSummary summary = localInertialBundleAdjustment(s.map, s.keyframes, s.rig, {});
  EXPECT_EQ(summary.inertial_factors, s.keyframes.size() - 1);
  EXPECT_EQ(summary.keyframes_optimized, s.keyframes.size() - 1);
  EXPECT_LT((s.map.keyFrame(s.keyframes[0]).T_world_imu.translation() - s.truth[0].T_world_body.translation()).norm(), 1e-9);
  for (std::size_t k = 0; k < s.keyframes.size(); ++k) {
    EXPECT_LT((s.map.keyFrame(s.keyframes[k]).velocity - s.truth[k].velocity).norm(), 0.01) << "keyframe " << k;
  }
}

// The unlocked solve tells, under the lock it wrote with, how each window keyframe moved and which points
// it held: what tracking and local mapping added meanwhile can follow (solve_followers.hpp).
TEST(LocalInertialBundleAdjustment, AnUnlockedSolveReportsWhatItMovedUnderTheWriteLock) {
  Scene s;
  const std::vector<KeyFrameId> window(s.keyframes.end() - 4, s.keyframes.end());
  std::map<KeyFrameId, SE3> before;
  for (const KeyFrameId id : window) {
    KeyFrame& kf = s.map.keyFrame(id);
    kf.T_world_imu = kf.T_world_imu * SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.02, -0.01, 0.01));
    before.emplace(id, kf.T_world_imu);
  }
  std::map<KeyFrameId, SE3> moved;
  std::set<MapPointId> points;
  const UnlockedSolve unlocked{[] { return true; },
                               [&](const std::map<KeyFrameId, SE3>& m, const std::set<MapPointId>& p) {
                                 EXPECT_FALSE(s.map.mutex().try_lock_shared());
                                 moved = m;
                                 points = p;
                               }};
  const LocalBundleAdjustmentSummary summary = localInertialBundleAdjustment(s.map, window, s.rig, {}, &unlocked);
  ASSERT_EQ(moved.size(), window.size());
  EXPECT_EQ(points.size(), summary.points);
  for (const KeyFrameId id : window) {
    const SE3& after = s.map.keyFrame(id).T_world_imu;
    EXPECT_TRUE((moved.at(id) * before.at(id)).matrix().isApprox(after.matrix(), 1e-9)) << id;
    EXPECT_GT((after.translation() - before.at(id).translation()).norm(), 1e-4) << id;  // the solve moved it
  }
  EXPECT_TRUE(s.map.mutex().try_lock());
  s.map.mutex().unlock();
}

// Step 3 of the plan integration: a keyframe's stored plan target pulls it across its wall's normal.
TEST(LocalInertialBundleAdjustment, APlanPriorPullsItsKeyframeAcrossTheWall) {
  const auto shiftAcross = [](bool priors) {
    Scene s;
    const std::vector<KeyFrameId> window(s.keyframes.end() - 6, s.keyframes.end());
    KeyFrame& kf = s.map.keyFrame(window.back());
    const SE3 target(kf.T_world_imu.rotation(), kf.T_world_imu.translation() + Eigen::Vector3d(0.1, 0.0, 0.0));
    kf.plan_prior = KeyFrame::PlanPrior{target, {Eigen::Vector3d::UnitX()}};
    const double x_before = kf.T_world_imu.translation().x();
    LocalBundleAdjustmentParams params;
    params.plan_priors = priors;
    const LocalBundleAdjustmentSummary summary = localInertialBundleAdjustment(s.map, window, s.rig, params);
    EXPECT_EQ(summary.plan_priors, priors ? 1u : 0u);
    return s.map.keyFrame(window.back()).T_world_imu.translation().x() - x_before;
  };
  // Hundreds of reprojections hold the pose (without the prior it moves a fraction of a mm with the
  // pixel noise); the softer local-BA profile (sigma 1 cm across the wall) still pulls it towards the
  // target, several times farther.
  const double with_prior = shiftAcross(true), without = shiftAcross(false);
  EXPECT_GT(with_prior - without, 5e-4);
}

TEST(LocalInertialBundleAdjustment, RefusesAWindowThatIsNotAnImuChain) {
  Scene s;
  EXPECT_THROW(localInertialBundleAdjustment(s.map, {}, s.rig, {}), Error);
  // Keyframes 2 and 4: 4's IMU predecessor is 3, not 2.
  EXPECT_THROW(localInertialBundleAdjustment(s.map, {s.keyframes[2], s.keyframes[4]}, s.rig, {}), Error);
  s.map.keyFrame(s.keyframes[5]).preintegration.reset();
  EXPECT_THROW(localInertialBundleAdjustment(s.map, {s.keyframes[4], s.keyframes[5]}, s.rig, {}), Error);
}

}  // namespace
}  // namespace mvp
