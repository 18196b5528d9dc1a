// Evaluate-with-Jacobians cost of every factor plugin, and of the autodiff references of the two hot
// factors (the speed-up the analytic Jacobians buy). scripts/factor_benchmarks.py reads these names.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "backend/values.hpp"
#include "factors/bias_random_walk_factor.hpp"
#include "factors/imu_gravity_scale_factor.hpp"
#include "factors/imu_preintegration_factor.hpp"
#include "factors/plan_prior_factor.hpp"
#include "factors/plane_alignment_factor.hpp"
#include "factors/plane_projection_factor.hpp"
#include "factors/pose_prior_4dof_factor.hpp"
#include "factors/pose_prior_factor.hpp"
#include "factors/reference/imu_preintegration_autodiff.hpp"
#include "factors/reference/reprojection_autodiff.hpp"
#include "factors/relative_4dof_factor.hpp"
#include "factors/reprojection_factor.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"

namespace mvp {
namespace {

// Everything a factor can be evaluated on, near (not at) the truth.
struct BenchValues {
  Values values;
  BenchValues() {
    const test::BodyState a = test::bodyStateAt(1.0), b = test::bodyStateAt(1.1);
    values.insertPose(X(0), a.T_world_body * SE3::exp((Vector6d() << 0.01, 0, -0.01, 0.02, 0.01, 0).finished()));
    values.insertPose(X(1), b.T_world_body);
    values.insertVelocity(V(0), a.velocity);
    values.insertVelocity(V(1), b.velocity);
    ImuBias bias;
    bias.gyro.x() = 0.001;
    values.insertBias(B(0), bias);
    values.insertBias(B(1), ImuBias());
    values.insertPoint(L(0), a.T_world_body * Eigen::Vector3d(3.0, 1.0, 0.5));
    values.insertVerticalPlane(W(0), VerticalPlane{0.3, 2.0});
    values.insertVerticalPlane(F(0), VerticalPlane{0.31, 2.05});
    values.insertGravityDirection(G(0), Eigen::Vector3d(0, 0, -1));
    values.insertScale(S(0), 1.0);
  }
};

void evaluateWithJacobians(benchmark::State& state, const ceres::CostFunction& cost, const std::vector<Key>& keys,
                           const Values& values) {
  std::vector<const double*> parameters;
  std::vector<std::vector<double>> jacobians;
  std::vector<double*> jacobian_pointers;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    parameters.push_back(values.data(keys[k]));
    jacobians.emplace_back(cost.num_residuals() * cost.parameter_block_sizes()[k]);
    jacobian_pointers.push_back(jacobians.back().data());
  }
  std::vector<double> residuals(cost.num_residuals());
  for (auto _ : state) {
    benchmark::DoNotOptimize(cost.Evaluate(parameters.data(), residuals.data(), jacobian_pointers.data()));
    benchmark::ClobberMemory();
  }
}

void benchFactor(benchmark::State& state, const Factor& factor) {
  static const BenchValues bench;
  const std::unique_ptr<ceres::CostFunction> cost = factor.costFunction();
  evaluateWithJacobians(state, *cost, factor.keys(), bench.values);
}

std::shared_ptr<ImuPreintegrator> benchPreintegration() {
  auto pre = std::make_shared<ImuPreintegrator>(PreintegrationParams::fromNoise(test::backToBackRig().imu), ImuBias());
  pre->integrateSamples(test::imuSamples(1.0, 1.1, 1000.0, ImuBias()), 1.0, 1.1);
  return pre;
}

Eigen::Vector2d benchPixel(const Rig& rig) {
  static const BenchValues bench;
  const Eigen::Vector3d p_cam =
      (bench.values.pose(X(0)) * rig.cameras[0].T_imu_cam).inverse() * bench.values.point(L(0));
  Eigen::Vector2d uv;
  rig.cameras[0].model->project(p_cam, &uv);
  return uv + Eigen::Vector2d(0.7, -0.4);
}

void BM_Reprojection_Analytic(benchmark::State& state) {
  const Rig rig = test::backToBackRig();
  benchFactor(state, ReprojectionFactor(X(0), L(0), rig.cameras[0], benchPixel(rig), 1.0));
}
BENCHMARK(BM_Reprojection_Analytic);

void BM_Reprojection_Autodiff(benchmark::State& state) {
  static const BenchValues bench;
  const Rig rig = test::backToBackRig();
  const std::unique_ptr<ceres::CostFunction> cost(reference::ReprojectionAutodiff::Create(
      rig.cameras[0].model->parameters(), rig.cameras[0].T_imu_cam, benchPixel(rig), 1.0));
  evaluateWithJacobians(state, *cost, {X(0), L(0)}, bench.values);
}
BENCHMARK(BM_Reprojection_Autodiff);

void BM_ReprojectionBearing_Analytic(benchmark::State& state) {
  const Rig rig = test::backToBackRig();
  benchFactor(state, ReprojectionFactor(X(0), L(0), rig.cameras[0], benchPixel(rig), 1.0, ReprojectionResidual::kBearing));
}
BENCHMARK(BM_ReprojectionBearing_Analytic);

void BM_ImuPreintegration_Analytic(benchmark::State& state) {
  benchFactor(state, ImuPreintegrationFactor({X(0), V(0), B(0), X(1), V(1)}, benchPreintegration()));
}
BENCHMARK(BM_ImuPreintegration_Analytic);

void BM_ImuPreintegration_Autodiff(benchmark::State& state) {
  static const BenchValues bench;
  const std::unique_ptr<ceres::CostFunction> cost(
      reference::ImuPreintegrationAutodiff::Create(benchPreintegration()->result()));
  evaluateWithJacobians(state, *cost, {X(0), V(0), B(0), X(1), V(1)}, bench.values);
}
BENCHMARK(BM_ImuPreintegration_Autodiff);

void BM_ImuGravityScale_Autodiff(benchmark::State& state) {
  benchFactor(state, ImuGravityScaleFactor({X(0), V(0), X(1), V(1), B(0), G(0), S(0)}, benchPreintegration()));
}
BENCHMARK(BM_ImuGravityScale_Autodiff);

void BM_BiasRandomWalk_Analytic(benchmark::State& state) {
  benchFactor(state, BiasRandomWalkFactor(B(0), B(1), 0.1, 2e-5, 2e-4));
}
BENCHMARK(BM_BiasRandomWalk_Analytic);

void BM_PlaneProjection_Autodiff(benchmark::State& state) {
  benchFactor(state, PlaneProjectionFactor(X(0), W(0), Eigen::Vector3d(0.6, 0.8, 0.0), 1.5, 0.02, 0.05));
}
BENCHMARK(BM_PlaneProjection_Autodiff);

void BM_PlaneAlignment_Analytic(benchmark::State& state) { benchFactor(state, PlaneAlignmentFactor(W(0), F(0), 1e-3, 1e-3)); }
BENCHMARK(BM_PlaneAlignment_Analytic);

void BM_Relative4Dof_Autodiff(benchmark::State& state) {
  benchFactor(state, Relative4DofFactor(X(0), X(1), Pose4Dof{0.1, Eigen::Vector3d(0.5, 0.1, 0.0)}, 0.01, 0.05));
}
BENCHMARK(BM_Relative4Dof_Autodiff);

void BM_PlanPrior_Autodiff(benchmark::State& state) {
  benchFactor(state, PlanPriorFactor(X(1), test::bodyStateAt(1.1).T_world_body, {Eigen::Vector3d::UnitX()},
                                     PlanPriorWeights::localBundleAdjustment()));
}
BENCHMARK(BM_PlanPrior_Autodiff);

void BM_PosePrior_Autodiff(benchmark::State& state) { benchFactor(state, PosePriorFactor(X(0), SE3(), 0.01, 0.01)); }
BENCHMARK(BM_PosePrior_Autodiff);

void BM_PosePrior4Dof_Autodiff(benchmark::State& state) {
  benchFactor(state, PosePrior4DofFactor(X(0), Pose4Dof{}, 0.01, 0.01));
}
BENCHMARK(BM_PosePrior4Dof_Autodiff);

}  // namespace
}  // namespace mvp
