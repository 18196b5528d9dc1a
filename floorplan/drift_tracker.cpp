#include "floorplan/drift_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {

DriftTracker::DriftTracker(double parallel_dot, double initial_length_m)
    : parallel_dot_(parallel_dot), initial_length_m_(initial_length_m) {}

void DriftTracker::addTravel(double metres) { odometer_ += std::max(0.0, metres); }

void DriftTracker::acceptExterior(const Eigen::Vector2d& normal) {
  const Eigen::Vector2d n = normal.normalized();
  // Older resets parallel to this one are superseded (the newest parallel reset is what l uses).
  resets_.erase(std::remove_if(resets_.begin(), resets_.end(),
                               [&](const Reset& r) { return std::abs(r.normal.dot(n)) >= parallel_dot_; }),
                resets_.end());
  resets_.push_back({n, odometer_});
}

double DriftTracker::lengthSince(const Eigen::Vector2d& normal) const {
  const Eigen::Vector2d n = normal.normalized();
  double last = -initial_length_m_;  // the initial pose is a reference at odometer 0
  for (const auto& r : resets_) {
    if (std::abs(r.normal.dot(n)) >= parallel_dot_) last = std::max(last, r.odometer);
  }
  return odometer_ - last;
}

}  // namespace mvp
