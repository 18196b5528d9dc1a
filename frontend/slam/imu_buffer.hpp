#pragma once
// The IMU samples a tracker still needs, in time order: preintegration between keyframes and frames,
// the gyro rotation for matching, and propagation of frames that are not tracked. Samples older than
// what the caller says it still needs are dropped, so a long run keeps a few seconds only.
#include <deque>
#include <memory>
#include <vector>

#include "core/imu.hpp"
#include "factors/imu_preintegrator.hpp"

namespace mvp {

class ImuBuffer {
 public:
  // Samples must come in increasing time; an out-of-order or repeated stamp is ignored.
  void push(const ImuSample& sample);
  bool covers(double t0, double t1) const;
  double latest() const { return samples_.empty() ? -1e300 : samples_.back().t; }
  // The IMU over [t0, t1] about `bias`; throws mvp::Error when the buffer does not cover it.
  std::shared_ptr<ImuPreintegrator> preintegrate(double t0, double t1, const ImuBias& bias,
                                                 const PreintegrationParams& params) const;
  // Mean specific force and angular rate over [t0, t1] (a level and bias guess at rest).
  bool mean(double t0, double t1, Eigen::Vector3d* accel, Eigen::Vector3d* gyro) const;
  // Drops the samples before t (keeping one at or before it, for interpolation).
  void dropBefore(double t);

 private:
  std::vector<ImuSample> slice(double t0, double t1) const;

  std::deque<ImuSample> samples_;
};

}  // namespace mvp
