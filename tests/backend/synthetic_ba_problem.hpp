#pragma once
// The synthetic visual-inertial bundle adjustment shared by the BA test and the BA benchmark: keyframes
// every 0.1 s along the analytic trajectory, each seeing the room's points through both fisheye cameras
// (pixel noise 0.5 px, within 85 degrees of the axis, each point kept in at most 8 keyframes), IMU preintegration and bias random walk
// between consecutive keyframes, the first pose fixed as the gauge, and a noisy start.
#include <numbers>
#include <random>

#include "backend/factor_graph.hpp"
#include "backend/values.hpp"
#include "factors/bias_random_walk_factor.hpp"
#include "factors/imu_preintegration_factor.hpp"
#include "factors/reprojection_factor.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"

namespace mvp::test {

struct SyntheticBundleAdjustment {
  Rig rig = backToBackRig();
  Values truth;
  Values start;
  FactorGraph graph;
  std::size_t observations = 0;
};

inline ImuBias syntheticTrueBias() {
  ImuBias bias;
  bias.gyro = Eigen::Vector3d(0.002, -0.001, 0.003);
  bias.accel = Eigen::Vector3d(0.05, -0.03, 0.02);
  return bias;
}

inline SyntheticBundleAdjustment makeSyntheticBundleAdjustment(int keyframes, int point_count, unsigned seed = 1) {
  constexpr double kT0 = 0.5, kDt = 0.1, kPixelSigma = 0.5;
  constexpr std::size_t kMaxObservationsPerPoint = 8;
  SyntheticBundleAdjustment ba;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const ImuBias bias = syntheticTrueBias();
  const auto noise3 = [&](double sigma) -> Eigen::Vector3d { return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * sigma; };

  for (int k = 0; k < keyframes; ++k) {
    const BodyState s = bodyStateAt(kT0 + k * kDt);
    ba.truth.insertPose(X(k), s.T_world_body);
    ba.truth.insertVelocity(V(k), s.velocity);
    ba.truth.insertBias(B(k), bias);
    Vector6d xi;
    xi << noise3(0.01), noise3(0.05);
    ba.start.insertPose(X(k), k == 0 ? s.T_world_body : s.T_world_body * SE3::exp(xi));
    ba.start.insertVelocity(V(k), s.velocity + noise3(0.05));
    ba.start.insertBias(B(k), ImuBias());
  }
  ba.graph.fix(X(0));

  const std::vector<Eigen::Vector3d> points = roomPoints(point_count, rng);
  for (int j = 0; j < point_count; ++j) {
    struct Seen {
      int keyframe;
      std::size_t camera;
      Eigen::Vector2d uv;
    };
    std::vector<Seen> seen;
    for (int k = 0; k < keyframes; ++k) {
      const SE3 body = ba.truth.pose(X(k));
      for (std::size_t c = 0; c < ba.rig.cameras.size(); ++c) {
        const Eigen::Vector3d p_cam = (body * ba.rig.cameras[c].T_imu_cam).inverse() * points[j];
        Eigen::Vector2d uv;
        // Keep a margin from the lens edge (100 degrees) and near points, so the noisy start still
        // projects every observation.
        const double off_axis = std::atan2(p_cam.head<2>().norm(), p_cam.z());
        if (p_cam.norm() < 1.0 || off_axis > 85.0 * std::numbers::pi / 180.0) continue;
        if (!ba.rig.cameras[c].model->project(p_cam, &uv)) continue;
        seen.push_back({k, c, uv});
        break;  // a point in the narrow overlap counts for one camera
      }
    }
    if (seen.size() < 2) continue;
    ba.truth.insertPoint(L(j), points[j]);
    ba.start.insertPoint(L(j), points[j] + noise3(0.1));
    const double stride = std::max(1.0, static_cast<double>(seen.size()) / kMaxObservationsPerPoint);
    for (double i = 0; i < seen.size(); i += stride) {
      const Seen& o = seen[static_cast<std::size_t>(i)];
      const Eigen::Vector2d uv = o.uv + Eigen::Vector2d(normal(rng), normal(rng)) * kPixelSigma;
      ba.graph.emplace<ReprojectionFactor>(X(o.keyframe), L(j), ba.rig.cameras[o.camera], uv, kPixelSigma);
      ++ba.observations;
    }
  }

  const PreintegrationParams params = PreintegrationParams::fromNoise(ba.rig.imu);
  for (int k = 0; k + 1 < keyframes; ++k) {
    const double t0 = kT0 + k * kDt, t1 = t0 + kDt;
    auto pre = std::make_shared<ImuPreintegrator>(params, ImuBias());
    pre->integrateSamples(imuSamples(t0, t1, ba.rig.imu.rate_hz, bias), t0, t1);
    ba.graph.emplace<ImuPreintegrationFactor>(std::vector<Key>{X(k), V(k), B(k), X(k + 1), V(k + 1)}, pre);
    ba.graph.emplace<BiasRandomWalkFactor>(B(k), B(k + 1), kDt, ba.rig.imu.gyro_random_walk,
                                           ba.rig.imu.accel_random_walk);
  }
  return ba;
}

}  // namespace mvp::test
