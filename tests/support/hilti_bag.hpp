#pragma once
// Writes a small ROS 2 bag in the Hilti layout (two CompressedImage JPEG topics, one Imu topic, stamps
// +10000 s) for the bag reader, converter and source tests.
#include <string>

namespace mvp::test {

struct HiltiBagOptions {
  int frames = 10;             // per camera, 30 Hz
  int imu_per_frame = 33;      // ~1 kHz
  int width = 64;
  int height = 48;
  int corrupt_frame = -1;      // this cam0 frame gets an undecodable payload
};

// Returns the bag folder (dir/name).
std::string writeHiltiBag(const std::string& dir, const std::string& name, const HiltiBagOptions& options = {});

// Deterministic IMU value of sample i (so tests can compare what they read back).
double testImuValue(int i, int axis);

}  // namespace mvp::test
