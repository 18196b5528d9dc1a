#include "frontend/inertial/inertial_initializer.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "backend/factor_graph.hpp"
#include "backend/optimizer.hpp"
#include "core/error.hpp"
#include "factors/bias_prior_factor.hpp"
#include "factors/imu_gravity_scale_factor.hpp"
#include "factors/pose_prior_factor.hpp"
#include "factors/scale_prior_factor.hpp"

namespace mvp {
namespace {

// The MAP is solved again while the scale it finds is more than this (in log) off the one its pose
// sigma was converted at: 1 % of the scale changes the sigma by 1 %, well inside what 2 mm states.
constexpr double kSigmaScaleAgreement = 0.01;
constexpr int kMaxSigmaPasses = 4;

struct LinearGuess {
  std::vector<Eigen::Vector3d> velocities;
  Eigen::Vector3d gravity;  // vector, visual frame
  double scale;
};

// Per keyframe pair, with the bias at its prior, the preintegration equations are linear in
// (v_i, v_j, gravity vector, scale):
//   R_i^T (s (p_j - p_i) - v_i dt - g dt^2 / 2) = dp,   R_i^T (v_j - v_i - g dt) = dv.
// With a scale prior one more row, s = 1 (unit weight: metres against metres), keeps the system
// determined at rest.
LinearGuess linearGuess(const InertialInitInput& input) {
  const int n = static_cast<int>(input.visual_poses.size());
  const int unknowns = 3 * n + 4;
  const int rows = 6 * (n - 1) + (input.log_scale_prior_sigma > 0.0 ? 1 : 0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, unknowns);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
  if (input.log_scale_prior_sigma > 0.0) {
    A(rows - 1, 3 * n + 3) = 1.0;
    b[rows - 1] = 1.0;
  }
  for (int k = 0; k + 1 < n; ++k) {
    const PreintegratedImu& pre = input.preintegrations[static_cast<std::size_t>(k)]->result();
    const Eigen::Matrix3d Rt = input.visual_poses[static_cast<std::size_t>(k)].rotation().transpose();
    const Eigen::Vector3d dp_visual = input.visual_poses[static_cast<std::size_t>(k + 1)].translation() -
                                      input.visual_poses[static_cast<std::size_t>(k)].translation();
    const double dt = pre.dt;
    const int row = 6 * k, vi = 3 * k, vj = 3 * (k + 1), g = 3 * n, s = 3 * n + 3;
    A.block<3, 3>(row, vi) = -Rt * dt;
    A.block<3, 3>(row, g) = -0.5 * Rt * dt * dt;
    A.block<3, 1>(row, s) = Rt * dp_visual;
    b.segment<3>(row) = pre.correctedDeltaP(input.bias_prior);
    A.block<3, 3>(row + 3, vi) = -Rt;
    A.block<3, 3>(row + 3, vj) = Rt;
    A.block<3, 3>(row + 3, g) = -Rt * dt;
    b.segment<3>(row + 3) = pre.correctedDeltaV(input.bias_prior);
  }
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  LinearGuess guess;
  for (int k = 0; k < n; ++k) guess.velocities.push_back(x.segment<3>(3 * k));
  guess.gravity = x.segment<3>(3 * n);
  guess.scale = x[3 * n + 3];
  return guess;
}

}  // namespace

InertialInitParams InertialInitParams::fromConfig(const ConfigNode& node) {
  InertialInitParams p;
  p.gravity_magnitude = node.getInRange<double>("gravity_magnitude", p.gravity_magnitude, 9.7, 9.9);
  p.sigma_gyro_bias = node.getInRange<double>("sigma_gyro_bias", p.sigma_gyro_bias, 1e-9, 10.0);
  p.sigma_accel_bias = node.getInRange<double>("sigma_accel_bias", p.sigma_accel_bias, 1e-9, 100.0);
  p.max_log_scale_sigma = node.getInRange<double>("max_log_scale_sigma", p.max_log_scale_sigma, 1e-6, 10.0);
  p.max_accel_bias = node.getInRange<double>("max_accel_bias", p.max_accel_bias, 0.0, 100.0);
  p.max_iterations = node.getInRange<int>("max_iterations", p.max_iterations, 1, 10000);
  p.visual_position_sigma_m = node.getInRange<double>("visual_position_sigma_m", p.visual_position_sigma_m, 1e-6, 10.0);
  p.visual_rotation_sigma_rad =
      node.getInRange<double>("visual_rotation_sigma_rad", p.visual_rotation_sigma_rad, 1e-9, 1.0);
  return p;
}

Eigen::Matrix3d gravityAlignment(const Eigen::Vector3d& gravity_direction) {
  return Eigen::Quaterniond::FromTwoVectors(gravity_direction, Eigen::Vector3d(0, 0, -1)).toRotationMatrix();
}

InertialInitResult initializeInertial(const InertialInitInput& input, const InertialInitParams& params) {
  const std::size_t n = input.visual_poses.size();
  if (n < 3) throw Error("inertial initialization", "", "needs at least 3 keyframes, got " + std::to_string(n));
  if (input.preintegrations.size() != n - 1) {
    throw Error("inertial initialization", "", "needs one preintegration per consecutive keyframe pair");
  }
  InertialInitResult result;
  const auto plausible = [&params](double scale) { return scale > params.min_scale && scale < params.max_scale; };
  const LinearGuess guess = linearGuess(input);
  if (!plausible(guess.scale) || guess.gravity.norm() < 1e-6) {
    result.failure = "the linear alignment gives no positive scale (" + std::to_string(guess.scale) + ")";
    return result;
  }

  // The keyframe poses are not fixed but held by priors at the visual map's values: fixed poses would
  // put the map's noise into the IMU residuals scaled by s, and a smaller scale would look better. Their
  // sigma is metric, so in the visual map's units it depends on the scale being estimated. Converted at
  // the linear guess's scale, the problem itself moved with the guess (a seeded synthetic window ended at
  // 0.88 or 0.94 of the true scale by the weight of the guess's prior row alone). So the MAP is solved
  // again, from its answer, with the sigma at the scale it found, until the two agree.
  Values values;
  for (std::size_t k = 0; k < n; ++k) {
    values.insertPose(X(k), input.visual_poses[k]);
    values.insertVelocity(V(k), guess.velocities[k]);
  }
  values.insertBias(B(0), input.bias_prior);
  values.insertGravityDirection(G(0), guess.gravity.normalized());
  values.insertScale(S(0), guess.scale);
  const bool scale_known = input.log_scale_prior_sigma > 0.0;
  OptimizerOptions options;
  options.linear_solver = ceres::DENSE_QR;  // a few dozen variables, all coupled through G and S
  options.max_iterations = params.max_iterations;
  Optimizer optimizer(options);
  OptimizationSummary summary;
  double sigma_scale = guess.scale;  // the scale the poses' metric sigma is converted at
  for (int pass = 0; pass < kMaxSigmaPasses; ++pass) {
    FactorGraph graph;
    for (std::size_t k = 0; k < n; ++k) {
      graph.emplace<PosePriorFactor>(X(k), input.visual_poses[k], params.visual_rotation_sigma_rad,
                                     params.visual_position_sigma_m / sigma_scale);
    }
    for (std::size_t k = 0; k + 1 < n; ++k) {
      graph.emplace<ImuGravityScaleFactor>(std::vector<Key>{X(k), V(k), X(k + 1), V(k + 1), B(0), G(0), S(0)},
                                           input.preintegrations[k], params.gravity_magnitude);
    }
    graph.emplace<BiasPriorFactor>(B(0), input.bias_prior, params.sigma_gyro_bias, params.sigma_accel_bias);
    if (scale_known) graph.emplace<ScalePriorFactor>(S(0), 1.0, input.log_scale_prior_sigma);
    summary = optimizer.optimize(graph, values);
    const double found = values.scale(S(0));
    // Outside the plausible range the window is refused below; solving again with the sigma converted
    // at such a scale (tour_floor_EG's seeded start found 1.6e-12) let the solver step to infinity.
    if (!summary.usable || !plausible(found) || std::abs(std::log(found / sigma_scale)) < kSigmaScaleAgreement) break;
    sigma_scale = found;
  }
  result.final_cost = summary.final_cost;
  result.scale = values.scale(S(0));
  result.gravity_visual = values.gravityDirection(G(0));
  result.R_world_visual = gravityAlignment(result.gravity_visual);
  result.bias = values.bias(B(0));
  for (std::size_t k = 0; k < n; ++k) result.velocities_visual.push_back(values.velocity(V(k)));
  if (!summary.usable) {
    result.failure = "the solver failed: " + summary.report;
    return result;
  }
  if (!plausible(result.scale)) {
    result.failure = "implausible scale " + std::to_string(result.scale);
    return result;
  }
  try {
    result.log_scale_sigma = std::sqrt(optimizer.marginalCovariance(S(0))(0, 0));
  } catch (const Error&) {
    result.failure = "the scale is not observable (rank-deficient problem)";
    return result;
  }
  result.imu_log_scale_sigma = result.log_scale_sigma;
  if (scale_known) {
    // 1/sigma_post^2 = 1/sigma_imu^2 + 1/sigma_prior^2.
    const double imu_information = 1.0 / (result.log_scale_sigma * result.log_scale_sigma) -
                                   1.0 / (input.log_scale_prior_sigma * input.log_scale_prior_sigma);
    result.imu_log_scale_sigma = imu_information > 0.0 ? 1.0 / std::sqrt(imu_information)
                                                       : std::numeric_limits<double>::infinity();
  }
  result.scale_observed = result.imu_log_scale_sigma <= params.max_log_scale_sigma;
  if (!scale_known && !result.scale_observed) {
    result.failure = "the scale is not observable enough: sigma(log s) = " + std::to_string(result.log_scale_sigma);
  } else if (result.bias.accel.norm() > params.max_accel_bias) {
    result.failure = "implausible accelerometer bias " + std::to_string(result.bias.accel.norm()) + " m/s^2";
  } else {
    result.success = true;
  }
  return result;
}

}  // namespace mvp
