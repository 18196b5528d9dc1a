#pragma once
// TUM trajectory files: one pose per line, "t tx ty tz qx qy qz qw" (seconds, metres, Hamilton
// quaternion), '#' comment lines. Trajectories we write are cam0 in the plan frame (docs/datasets.md).
#include <string>
#include <vector>

#include "core/geometry/se3.hpp"

namespace mvp {

struct StampedPose {
  double t = 0.0;  // seconds
  SE3 pose;
};

// Throws mvp::Error(path, "line N", reason) on a malformed line: not 8 fields, a non-number, a
// quaternion whose norm is off 1 by more than a rounding tolerance, or a time not after the previous one.
std::vector<StampedPose> readTum(const std::string& path);

// Writes at full precision to a temporary file beside `path`, then renames it over `path`, so an
// existing file is replaced whole or not at all. An empty header_comment writes no header line.
// Throws mvp::Error when a time is not increasing or a value is not finite (the file would not read back).
void writeTum(const std::string& path, const std::vector<StampedPose>& poses,
              const std::string& header_comment = "timestamp tx ty tz qx qy qz qw");

}  // namespace mvp
