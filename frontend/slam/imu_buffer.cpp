#include "frontend/slam/imu_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/error.hpp"

namespace mvp {

ImuBuffer::ImuBuffer(const ImuBuffer& other) {
  const std::shared_lock lock(other.mutex_);
  samples_ = other.samples_;
}

ImuBuffer& ImuBuffer::operator=(const ImuBuffer& other) {
  if (this == &other) return *this;
  std::deque<ImuSample> samples;
  {
    const std::shared_lock lock(other.mutex_);
    samples = other.samples_;
  }
  const std::unique_lock lock(mutex_);
  samples_ = std::move(samples);
  return *this;
}

void ImuBuffer::push(const ImuSample& sample) {
  const std::unique_lock lock(mutex_);
  if (!samples_.empty() && !(sample.t > samples_.back().t)) return;
  samples_.push_back(sample);
}

bool ImuBuffer::covers(double t0, double t1) const {
  const std::shared_lock lock(mutex_);
  return coversUnlocked(t0, t1);
}

double ImuBuffer::latest() const {
  const std::shared_lock lock(mutex_);
  return samples_.empty() ? -1e300 : samples_.back().t;
}

bool ImuBuffer::coversUnlocked(double t0, double t1) const {
  return !samples_.empty() && samples_.front().t <= t0 && samples_.back().t >= t1;
}

std::vector<ImuSample> ImuBuffer::slice(double t0, double t1) const {
  const auto by_time = [](const ImuSample& s, double t) { return s.t < t; };
  auto first = std::lower_bound(samples_.begin(), samples_.end(), t0, by_time);
  if (first != samples_.begin() && (first == samples_.end() || first->t > t0)) --first;
  auto last = std::lower_bound(first, samples_.end(), t1, by_time);
  if (last != samples_.end()) ++last;
  return std::vector<ImuSample>(first, last);
}

std::shared_ptr<ImuPreintegrator> ImuBuffer::preintegrate(double t0, double t1, const ImuBias& bias,
                                                          const PreintegrationParams& params) const {
  const std::shared_lock lock(mutex_);
  auto preintegrator = std::make_shared<ImuPreintegrator>(params, bias);
  preintegrator->integrateSamples(slice(t0, t1), t0, t1);
  return preintegrator;
}

bool ImuBuffer::mean(double t0, double t1, Eigen::Vector3d* accel, Eigen::Vector3d* gyro) const {
  const std::shared_lock lock(mutex_);
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  int n = 0;
  for (const ImuSample& s : samples_) {
    if (s.t < t0 || s.t > t1) continue;
    a += s.accel;
    w += s.gyro;
    ++n;
  }
  if (n == 0) return false;
  *accel = a / n;
  *gyro = w / n;
  return true;
}

std::optional<double> ImuBuffer::specificForceSpread(double t0, double t1) const {
  const std::shared_lock lock(mutex_);
  std::vector<double> magnitudes;
  for (const ImuSample& s : slice(t0, t1)) {
    if (s.t >= t0 && s.t <= t1) magnitudes.push_back(s.accel.norm());
  }
  if (magnitudes.size() < 2) return std::nullopt;
  double mean = 0.0;
  for (const double f : magnitudes) mean += f;
  mean /= static_cast<double>(magnitudes.size());
  double sum_sq = 0.0;
  for (const double f : magnitudes) sum_sq += (f - mean) * (f - mean);
  return std::sqrt(sum_sq / static_cast<double>(magnitudes.size() - 1));
}

bool ImuBuffer::atRest(double t0, double t1, const ImuBias& bias, const PreintegrationParams& noise) const {
  constexpr int kMinSamples = 20;
  constexpr double kNoiseFactor = 1.5, kMaxRate = 0.05, kMaxForceOffGravity = 0.1;
  const std::shared_lock lock(mutex_);
  if (t1 <= t0 || !coversUnlocked(t0, t1)) return false;
  std::vector<ImuSample> samples = slice(t0, t1);
  std::erase_if(samples, [&](const ImuSample& s) { return s.t < t0 || s.t > t1; });
  if (samples.size() < static_cast<std::size_t>(kMinSamples)) return false;
  const double n = static_cast<double>(samples.size());
  const double rate = (n - 1.0) / (samples.back().t - samples.front().t);
  Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero(), accel_mean = Eigen::Vector3d::Zero();
  for (const ImuSample& s : samples) {
    gyro_mean += s.gyro / n;
    accel_mean += s.accel / n;
  }
  Eigen::Vector3d gyro_var = Eigen::Vector3d::Zero(), accel_var = Eigen::Vector3d::Zero();
  for (const ImuSample& s : samples) {
    gyro_var += (s.gyro - gyro_mean).cwiseAbs2() / n;
    accel_var += (s.accel - accel_mean).cwiseAbs2() / n;
  }
  const double gyro_sigma = noise.gyro_noise_density * std::sqrt(rate), accel_sigma = noise.accel_noise_density * std::sqrt(rate);
  return gyro_var.cwiseSqrt().maxCoeff() <= kNoiseFactor * gyro_sigma &&
         accel_var.cwiseSqrt().maxCoeff() <= kNoiseFactor * accel_sigma &&
         (gyro_mean - bias.gyro).norm() <= kMaxRate &&
         std::abs((accel_mean - bias.accel).norm() - noise.gravity.norm()) <= kMaxForceOffGravity;
}

std::optional<NavState> ImuBuffer::propagate(const NavState& from, const ImuBias& bias, double t,
                                             const Eigen::Vector3d& gravity_world) const {
  const std::shared_lock lock(mutex_);
  const double t0 = std::min(from.t, t), t1 = std::max(from.t, t);
  if (!coversUnlocked(t0, t1)) return std::nullopt;
  std::vector<ImuSample> samples = slice(t0, t1);
  // Clip to [t0, t1] with interpolated end samples, then walk from `from` towards t.
  const ImuSample first = interpolateImu(samples[0], samples[1], t0);
  const ImuSample last = interpolateImu(samples[samples.size() - 2], samples.back(), t1);
  std::erase_if(samples, [&](const ImuSample& s) { return s.t <= t0 || s.t >= t1; });
  samples.insert(samples.begin(), first);
  samples.push_back(last);
  if (t < from.t) std::reverse(samples.begin(), samples.end());
  NavState state = from;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    state = mvp::propagate(state, samples[k], samples[k + 1], bias, gravity_world);
  }
  return state;
}

}  // namespace mvp
