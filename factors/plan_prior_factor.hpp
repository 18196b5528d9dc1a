#pragma once
// `plan_prior`: the anisotropic unary prior of the floor-plan integration (paper Eq. aniso) pulling
// pose X(k) toward its corrected target. Residual [t - t_target; Log(R_target^T R)], information
//   diag(Lambda_t, lambda_r I3),  Lambda_t = tau I3 + s sum_{n in N_k} n n^T
// so the keyframe is stiff across every wall it observed and nearly free along the walls and vertically.
// In a 4-DoF graph roll and pitch are held by the manifold, leaving yaw as the rotation it constrains.
#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"
#include "factors/factor.hpp"

namespace mvp {

struct PlanPriorWeights {
  double s = 1e4;         // along-normal information
  double tau = 1.0;       // isotropic translation floor
  double lambda_r = 1e3;  // rotation information

  // The paper's table: propagation graph (tau 1, lambda_r 1e3) and local BA (tau 50, lambda_r 1e4).
  static PlanPriorWeights propagation() { return {1e4, 1.0, 1e3}; }
  static PlanPriorWeights localBundleAdjustment() { return {1e4, 50.0, 1e4}; }
  // Keys s, tau, lambda_r under `node` (all optional) overriding `defaults`.
  static PlanPriorWeights fromConfig(const ConfigNode& node, const PlanPriorWeights& defaults);
};

// The wall normals of a keyframe corrected again: the fresh ones, and the earlier ones not parallel
// (|n_a . n_b| >= parallel_dot) to any of them, so a second wall adds its axis and the same wall replaces it.
std::vector<Eigen::Vector3d> mergeWallNormals(const std::vector<Eigen::Vector3d>& earlier,
                                              const std::vector<Eigen::Vector3d>& fresh, double parallel_dot);

class PlanPriorFactor final : public Factor {
 public:
  PlanPriorFactor() = default;
  PlanPriorFactor(Key pose, const SE3& target, const std::vector<Eigen::Vector3d>& wall_normals,
                  const PlanPriorWeights& weights);

  std::string type() const override { return "plan_prior"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: target {q, t}, normals [[nx, ny, nz], ...], profile propagation|local_ba (default
  // propagation), and s / tau / lambda_r overriding the profile.
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

  // The 3x3 translation information Lambda_t.
  Eigen::Matrix3d translationInformation() const;

 private:
  void check();
  SE3 target_;
  std::vector<Eigen::Vector3d> normals_;
  PlanPriorWeights weights_;
};

}  // namespace mvp
