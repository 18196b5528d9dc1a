#pragma once
// The IMU samples of a run, in time order: preintegration between keyframes and frames, the gyro
// rotation for matching, and strapdown propagation of frames that cannot be tracked. All samples are
// kept (56 bytes each: about 11 MB for 200 s at 1 kHz), so a frame of any time can be reached.
#include <deque>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <vector>

#include "core/imu.hpp"
#include "core/imu_strapdown.hpp"
#include "factors/imu_preintegrator.hpp"

namespace mvp {

// Tracking's thread pushes the samples while local mapping's reads them (the frames it re-places after
// the IMU initialization): every call takes the buffer's lock.
class ImuBuffer {
 public:
  ImuBuffer() = default;
  ImuBuffer(const ImuBuffer& other);
  ImuBuffer& operator=(const ImuBuffer& other);

  // Samples must come in increasing time; an out-of-order or repeated stamp is ignored.
  void push(const ImuSample& sample);
  bool covers(double t0, double t1) const;
  double latest() const;
  // The IMU over [t0, t1] about `bias`; throws mvp::Error when the buffer does not cover it.
  std::shared_ptr<ImuPreintegrator> preintegrate(double t0, double t1, const ImuBias& bias,
                                                 const PreintegrationParams& params) const;
  // Mean specific force and angular rate over [t0, t1] (a level and bias guess at rest).
  bool mean(double t0, double t1, Eigen::Vector3d* accel, Eigen::Vector3d* gyro) const;
  // Standard deviation of the specific force's magnitude over [t0, t1] (walking shakes it, standing and
  // turning in place hardly); nullopt with fewer than two samples there.
  std::optional<double> specificForceSpread(double t0, double t1) const;
  // Whether the IMU stood still over [t0, t1]: every axis of gyro and accelerometer varies no more than
  // 1.5x its white noise at the sample rate (the noise densities of `noise`), the mean rate is within
  // 0.05 rad/s of the gyro bias and the mean specific force within 0.1 m/s^2 of gravity. A handheld
  // device's tremor makes it say no, which only costs the caller its zero-velocity bound.
  bool atRest(double t0, double t1, const ImuBias& bias, const PreintegrationParams& noise) const;
  // `from` carried to time t (earlier or later) by strapdown integration; nullopt when the buffer does
  // not cover the interval.
  std::optional<NavState> propagate(const NavState& from, const ImuBias& bias, double t,
                                    const Eigen::Vector3d& gravity_world) const;

 private:
  bool coversUnlocked(double t0, double t1) const;
  std::vector<ImuSample> slice(double t0, double t1) const;

  std::deque<ImuSample> samples_;
  mutable std::shared_mutex mutex_;
};

}  // namespace mvp
