#pragma once
// `imu_gravity_scale`: the preintegrated IMU between keyframes i and j of an up-to-scale visual map,
// for the inertial-only initialization. Besides the states it estimates the gravity direction G(0) in
// the visual map's frame (a unit vector, gravity = g G) and the map scale S(0) (metric = s visual):
//   r_R = Log(dR(bg)^T Ri^T Rj)
//   r_v = Ri^T (vj - vi - g G dt) - dv(b)
//   r_p = Ri^T (s (pj - pi) - vi dt - g G dt^2 / 2) - dp(b)
// on X(i), V(i), X(j), V(j), B (one bias for the window), G, S; velocities are metric.
// Autodiff: it runs once per initialization, not in the hot loop.
#include <memory>

#include "factors/factor.hpp"
#include "factors/imu_preintegrator.hpp"

namespace mvp {

class ImuGravityScaleFactor final : public Factor {
 public:
  ImuGravityScaleFactor() = default;
  // keys: X(i), V(i), X(j), V(j), B, G, S.
  ImuGravityScaleFactor(const std::vector<Key>& keys, std::shared_ptr<const ImuPreintegrator> preintegrator,
                        double gravity_magnitude = 9.81);

  std::string type() const override { return "imu_gravity_scale"; }
  std::unique_ptr<ceres::CostFunction> costFunction() const override;
  // params: as imu_preintegration (samples, t0, t1, bias, noise, gravity).
  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) override;

 private:
  std::shared_ptr<const ImuPreintegrator> preintegrator_;
  double gravity_magnitude_ = 9.81;
};

}  // namespace mvp
