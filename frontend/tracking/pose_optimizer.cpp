#include "frontend/tracking/pose_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "backend/factor_error.hpp"
#include "backend/factor_graph.hpp"
#include "backend/optimizer.hpp"
#include "backend/values.hpp"
#include "core/error.hpp"
#include "factors/pose_prior_factor.hpp"

namespace mvp {
namespace {

std::unique_ptr<ReprojectionFactor> makeFactor(const Rig& rig, const PoseObservation& o, std::size_t index,
                                               const ScalePyramid& pyramid, const PoseOptimizerParams& params) {
  return std::make_unique<ReprojectionFactor>(X(0), L(index), rig.camera(static_cast<std::size_t>(o.camera)), o.uv,
                                              params.pixel_sigma * pyramid.scale(o.level), params.residual);
}


}  // namespace

PoseOptimizerParams PoseOptimizerParams::fromConfig(const ConfigNode& node) {
  PoseOptimizerParams p;
  p.pixel_sigma = node.getInRange<double>("pixel_sigma", p.pixel_sigma, 0.01, 100.0);
  p.chi2_threshold = node.getInRange<double>("chi2_threshold", p.chi2_threshold, 0.1, 1000.0);
  p.rounds = node.getInRange<int>("rounds", p.rounds, 1, 20);
  p.iterations_per_round = node.getInRange<int>("iterations_per_round", p.iterations_per_round, 1, 1000);
  const std::string residual = node.get<std::string>("residual", "pixel");
  if (residual == "pixel") {
    p.residual = ReprojectionResidual::kPixel;
  } else if (residual == "bearing") {
    p.residual = ReprojectionResidual::kBearing;
  } else {
    node.fail("residual", "expected pixel or bearing, got '" + residual + "'");
  }
  return p;
}

PoseOptimizationResult optimizePose(const Rig& rig, const SE3& initial, const std::vector<PoseObservation>& observations,
                                    const ScalePyramid& pyramid, const PoseOptimizerParams& params,
                                    const std::optional<PosePrior>& prior) {
  Values values;
  values.insertPose(X(0), initial);
  std::vector<std::unique_ptr<ReprojectionFactor>> factors;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    values.insertPoint(L(i), observations[i].point_world);
    factors.push_back(makeFactor(rig, observations[i], i, pyramid, params));
  }
  PoseOptimizationResult result;
  result.inliers.assign(observations.size(), true);
  // Observations whose point does not project at the start cannot enter the first round.
  for (std::size_t i = 0; i < factors.size(); ++i) result.inliers[i] = whitenedSquaredError(*factors[i], values).has_value();

  OptimizerOptions options;
  options.linear_solver = ceres::DENSE_QR;  // one 6-DoF block: dense is fastest
  options.max_iterations = params.iterations_per_round;
  Optimizer optimizer(options);
  const double huber = std::sqrt(params.chi2_threshold);
  for (int round = 0; round < params.rounds; ++round) {
    FactorGraph graph;
    std::size_t used = 0;
    for (std::size_t i = 0; i < factors.size(); ++i) {
      graph.fix(L(i));
      if (!result.inliers[i]) continue;
      std::unique_ptr<ReprojectionFactor> factor = makeFactor(rig, observations[i], i, pyramid, params);
      // Robust in all rounds but the last, which polishes on the inliers with plain least squares.
      if (round + 1 < params.rounds) factor->setLoss(RobustLoss::huber(huber));
      graph.add(std::move(factor));
      ++used;
    }
    if (used < 3) {
      if (round == 0) throw Error("pose optimization", "", "fewer than 3 usable observations (" + std::to_string(used) + ")");
      break;  // the rounds rejected nearly everything: the pose stays where the last round left it
    }
    if (prior) graph.emplace<PosePriorFactor>(X(0), prior->pose, prior->sigma_rotation_rad, prior->sigma_translation_m);
    optimizer.optimize(graph, values);
    for (std::size_t i = 0; i < factors.size(); ++i) {
      const std::optional<double> e = whitenedSquaredError(*factors[i], values);
      result.inliers[i] = e && *e < params.chi2_threshold;
    }
  }
  result.T_world_imu = values.pose(X(0));
  result.inlier_count = static_cast<std::size_t>(std::count(result.inliers.begin(), result.inliers.end(), true));
  return result;
}

}  // namespace mvp
