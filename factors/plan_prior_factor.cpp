#include "factors/plan_prior_factor.hpp"

#include <algorithm>
#include <cmath>

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Cholesky>
#include <limits>

#include "factors/config_reading.hpp"
#include "factors/jet_geometry.hpp"

namespace mvp {
namespace {

struct PlanPriorResidual {
  static ceres::CostFunction* Create(const SE3& target, const Eigen::Matrix3d& sqrt_info_t, double sqrt_info_r) {
    return new ceres::AutoDiffCostFunction<PlanPriorResidual, 6, 7>(
        new PlanPriorResidual{target.quaternion().conjugate(), target.translation(), sqrt_info_t, sqrt_info_r});
  }

  template <typename T>
  bool operator()(const T* x, T* residual) const {
    const Eigen::Quaternion<T> q = jet::quaternion(x);
    const jet::Vector3<T> dt = jet::translation(x) - target_t.cast<T>();
    const jet::Vector3<T> dphi = jet::log(Eigen::Quaternion<T>(target_q_inverse.cast<T>() * q));
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r.template head<3>() = sqrt_info_t.cast<T>() * dt;
    r.template tail<3>() = T(sqrt_info_r) * dphi;
    return true;
  }

  Eigen::Quaterniond target_q_inverse;
  Eigen::Vector3d target_t;
  Eigen::Matrix3d sqrt_info_t;
  double sqrt_info_r;
};

}  // namespace

std::vector<Eigen::Vector3d> mergeWallNormals(const std::vector<Eigen::Vector3d>& earlier,
                                              const std::vector<Eigen::Vector3d>& fresh, double parallel_dot) {
  std::vector<Eigen::Vector3d> merged = fresh;
  for (const Eigen::Vector3d& old : earlier) {
    const bool repeated = std::any_of(fresh.begin(), fresh.end(), [&](const Eigen::Vector3d& n) {
      return std::abs(n.dot(old)) >= parallel_dot;
    });
    if (!repeated) merged.push_back(old);
  }
  return merged;
}

PlanPriorWeights PlanPriorWeights::fromConfig(const ConfigNode& node, const PlanPriorWeights& defaults) {
  PlanPriorWeights w = defaults;
  w.s = node.getInRange<double>("s", w.s, 0.0, 1e12);
  w.tau = node.getInRange<double>("tau", w.tau, 1e-12, 1e12);
  w.lambda_r = node.getInRange<double>("lambda_r", w.lambda_r, 1e-12, 1e12);
  return w;
}

PlanPriorFactor::PlanPriorFactor(Key pose, const SE3& target, const std::vector<Eigen::Vector3d>& wall_normals,
                                 const PlanPriorWeights& weights)
    : target_(target), normals_(wall_normals), weights_(weights) {
  setKeys({pose}, 1);
  check();
}

void PlanPriorFactor::check() {
  requireFinite(target_.translation().data(), 3, "target.t");
  requireFinite(target_.quaternion().coeffs().data(), 4, "target.q");
  const double w[3] = {weights_.s, weights_.tau, weights_.lambda_r};
  requireFinite(w, 3, "weights");
  if (!(weights_.s >= 0.0 && weights_.tau > 0.0 && weights_.lambda_r > 0.0)) {
    throw Error("plan_prior factor", "weights", "need s >= 0, tau > 0 and lambda_r > 0");
  }
  for (Eigen::Vector3d& n : normals_) {
    requireFinite(n.data(), 3, "normals");
    if (!(n.norm() > 1e-9)) throw Error("plan_prior factor", "normals", "a wall normal is zero");
    n.normalize();
  }
}

Eigen::Matrix3d PlanPriorFactor::translationInformation() const {
  Eigen::Matrix3d info = weights_.tau * Eigen::Matrix3d::Identity();
  for (const Eigen::Vector3d& n : normals_) info += weights_.s * n * n.transpose();
  return info;
}

std::unique_ptr<ceres::CostFunction> PlanPriorFactor::costFunction() const {
  const Eigen::Matrix3d sqrt_info_t = Eigen::LLT<Eigen::Matrix3d>(translationInformation()).matrixU();
  return std::unique_ptr<ceres::CostFunction>(
      PlanPriorResidual::Create(target_, sqrt_info_t, std::sqrt(weights_.lambda_r)));
}

void PlanPriorFactor::configure(const std::vector<Key>& keys, const ConfigNode& params,
                                const FactorContext& /*context*/) {
  setKeys(keys, 1);
  target_ = factor_config::pose(params, "target");
  normals_.clear();
  for (const auto& n : params.get<std::vector<std::vector<double>>>("normals", {})) {
    if (n.size() != 3) params.fail("normals", "each normal is [nx, ny, nz]");
    normals_.emplace_back(n[0], n[1], n[2]);
  }
  const std::string profile = params.get<std::string>("profile", "propagation");
  if (profile == "propagation") weights_ = PlanPriorWeights::propagation();
  else if (profile == "local_ba") weights_ = PlanPriorWeights::localBundleAdjustment();
  else params.fail("profile", "expected propagation or local_ba, got '" + profile + "'");
  constexpr double kMax = std::numeric_limits<double>::max();
  weights_.s = params.getInRange<double>("s", weights_.s, 0.0, kMax);
  weights_.tau = params.getInRange<double>("tau", weights_.tau, 0.0, kMax);
  weights_.lambda_r = params.getInRange<double>("lambda_r", weights_.lambda_r, 0.0, kMax);
  check();
}

MVP_REGISTER_FACTOR(PlanPriorFactor, "plan_prior");

}  // namespace mvp
