#pragma once
// The travelled length l of the drift-aware association: distance travelled since the last accepted
// EXTERIOR association whose wall normal is parallel (|n_i . n_j| >= parallel_dot) to the direction asked
// about. Before any such association, l counts from the initial pose (plus a configurable start).
#include <Eigen/Core>
#include <vector>

namespace mvp {

class DriftTracker {
 public:
  explicit DriftTracker(double parallel_dot = 0.9, double initial_length_m = 0.0);

  // Adds travelled distance (the keyframe-to-keyframe path length).
  void addTravel(double metres);
  // Records an accepted exterior association with this wall normal at the current odometer.
  void acceptExterior(const Eigen::Vector2d& normal);
  // l for a wall with normal `normal`.
  double lengthSince(const Eigen::Vector2d& normal) const;
  double odometer() const { return odometer_; }

 private:
  struct Reset {
    Eigen::Vector2d normal;
    double odometer;
  };
  double parallel_dot_;
  double initial_length_m_;
  double odometer_ = 0.0;
  std::vector<Reset> resets_;  // one per direction class: a parallel reset replaces its predecessor
};

}  // namespace mvp
