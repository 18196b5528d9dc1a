#pragma once
// Constructed trajectories with known answers for the evaluation tests.
#include <cmath>
#include <vector>

#include "core/geometry/so3.hpp"
#include "core/io/tum.hpp"

namespace mvp::eval::test {

// A walk around a 20 m x 10 m rectangle-ish loop at 30 Hz with turning heading and some z motion, starting
// at t0: not collinear, so the SLAM alignment is determined.
inline std::vector<StampedPose> loopTrajectory(double t0 = 1000.0, double duration_s = 60.0, double rate_hz = 30.0) {
  std::vector<StampedPose> poses;
  const int count = static_cast<int>(std::lround(duration_s * rate_hz));
  for (int i = 0; i <= count; ++i) {
    const double t = t0 + i / rate_hz;
    const double a = 2.0 * M_PI * (t - t0) / duration_s;
    const Eigen::Vector3d p(20.0 + 10.0 * std::cos(a), 15.0 + 5.0 * std::sin(a), 1.2 + 0.1 * std::sin(3.0 * a));
    const Eigen::Matrix3d R = so3::exp(Eigen::Vector3d(0.1 * std::sin(a), 0.05, a + M_PI / 2));
    poses.push_back({t, SE3(R, p)});
  }
  return poses;
}

// Every pose moved by T (applied on the left: the same trajectory in another world frame).
inline std::vector<StampedPose> transformed(const std::vector<StampedPose>& poses, const SE3& T) {
  std::vector<StampedPose> out;
  for (const StampedPose& p : poses) out.push_back({p.t, T * p.pose});
  return out;
}

}  // namespace mvp::eval::test
