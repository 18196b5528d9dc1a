#include "frontend/slam/rest_bounded_dead_reckoning.hpp"

#include <algorithm>

namespace mvp {
namespace {
// Windows of a quarter second, stepped by 50 ms: long enough for the noise test to tell a slow start
// from rest (250 samples at 1 kHz), short enough to end the rest within a step of the first movement.
constexpr double kRestWindowS = 0.25, kRestStepS = 0.05;
}  // namespace

RestBoundedDeadReckoning::RestBoundedDeadReckoning(const ImuBuffer& imu, const NavState& from, const ImuBias& bias,
                                                   const PreintegrationParams& params, double earliest_t)
    : imu_(imu), from_(from), bias_(bias), gravity_(params.gravity) {
  for (double t = from.t; t - kRestWindowS >= earliest_t; t -= kRestStepS) {
    if (!imu.atRest(t - kRestWindowS, t, bias, params)) continue;
    if (const std::optional<NavState> at_rest = imu.propagate(from, bias, t, gravity_)) {
      rest_end_ = t;
      velocity_error_ = at_rest->v_world;
    }
    break;
  }
}

std::optional<SE3> RestBoundedDeadReckoning::poseAt(double t) const {
  const std::optional<NavState> state = imu_.propagate(from_, bias_, t, gravity_);
  if (!state || t >= from_.t || !rest_end_) return state ? std::optional<SE3>(state->pose()) : std::nullopt;
  // Back from `from`, the integrated velocity is off by velocity_error_ all the way: the position
  // error grows with the time back, up to the rest, where the device stood.
  const double walk_t = std::max(t, *rest_end_);
  const std::optional<NavState> walked = walk_t == t ? state : imu_.propagate(from_, bias_, walk_t, gravity_);
  if (!walked) return std::nullopt;
  return SE3(state->R_world_imu, walked->p_world + velocity_error_ * (from_.t - walk_t));
}

}  // namespace mvp
