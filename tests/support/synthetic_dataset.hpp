#pragma once
// A small dataset folder of the contract's layout with exact IMU data from an analytic motion, for
// end-to-end tests of the pipeline before (and independently of) the simulator. Images are tiny flat
// PNGs: the modules under test here use only their stamps.
#include <string>
#include <vector>

#include "core/geometry/se3.hpp"
#include "core/imu.hpp"
#include "core/io/tum.hpp"

namespace mvp::test {

// Smooth hand-held-like motion: translation of a few metres, rotation up to ~40 degrees on every axis.
struct AnalyticMotion {
  SE3 T_world_imu(double t) const;
  Eigen::Vector3d velocity(double t) const;
  // The exact IMU reading at t (gravity 9.81 along -z world, zero biases, no noise).
  ImuSample imu(double t) const;
};

struct SyntheticDatasetOptions {
  double t0 = 100.0;          // first camera frame, seconds
  double duration_s = 10.0;
  double camera_rate_hz = 20.0;
  double imu_rate_hz = 1000.0;
  double imu_lead_s = 0.5;    // IMU samples before the first frame
  double anchor_after_s = 5.0;  // init_pose.tum stamp, after the first frame (Hilti convention)
  bool write_init_pose = true;
};

// Writes the dataset; returns the cam0 ground truth that was written to groundtruth.tum.
std::vector<StampedPose> writeSyntheticDataset(const std::string& dir, const SyntheticDatasetOptions& options,
                                               const AnalyticMotion& motion = {});

// The two-camera rig written to calib/ (back-to-back equidistant cameras, as the Hilti rig).
SE3 syntheticT_imu_cam(int camera);

}  // namespace mvp::test
