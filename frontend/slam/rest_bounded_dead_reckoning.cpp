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
  double t = from.t;
  while (t - kRestWindowS >= earliest_t && !imu.atRest(t - kRestWindowS, t, bias, params)) t -= kRestStepS;
  if (t - kRestWindowS < earliest_t) return;
  const std::optional<NavState> at_rest_end = imu.propagate(from, bias, t, gravity_);
  if (!at_rest_end) return;
  rest_end_ = t;
  velocity_error_ = at_rest_end->v_world;
  rest_position_ = at_rest_end->p_world + velocity_error_ * (from.t - t);
  double start = t - kRestWindowS;  // the start of the earliest window at rest in a row
  for (double end = t - kRestStepS; end - kRestWindowS >= earliest_t && imu.atRest(end - kRestWindowS, end, bias, params);
       end -= kRestStepS) {
    start = end - kRestWindowS;
  }
  rest_start_ = start;
  if (start <= earliest_t) return;
  std::optional<NavState> at_rest_start = imu.propagate(from, bias, start, gravity_);
  if (!at_rest_start) return;
  at_rest_start->p_world = rest_position_;
  at_rest_start->v_world.setZero();
  before_rest_ = std::make_unique<RestBoundedDeadReckoning>(imu, *at_rest_start, bias, params, earliest_t);
}

std::optional<SE3> RestBoundedDeadReckoning::poseAt(double t) const {
  if (before_rest_ && t < *rest_start_) return before_rest_->poseAt(t);
  const std::optional<NavState> state = imu_.propagate(from_, bias_, t, gravity_);
  if (!state || t >= from_.t || !rest_end_) return state ? std::optional<SE3>(state->pose()) : std::nullopt;
  // Back from `from`, the integrated velocity is off by velocity_error_ all the way: the position
  // error grows with the time back, up to the rest, where the device stood.
  if (t <= *rest_end_) return SE3(state->R_world_imu, rest_position_);
  return SE3(state->R_world_imu, state->p_world + velocity_error_ * (from_.t - t));
}

}  // namespace mvp
