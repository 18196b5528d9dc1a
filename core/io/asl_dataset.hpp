#pragma once
// A dataset folder in the ASL/EuRoC layout plus the plan files (docs/datasets.md). open() reads and
// checks every CSV and that every listed image exists; images are decoded only by loadImage().
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/imu.hpp"

namespace mvp {

struct ImageRecord {
  std::int64_t t_ns = 0;
  std::string path;  // full path of the image file
};

// The dataset clock: whole seconds and the remainder separately, so the large part is not rounded
// through a product (IMU stamps are read this way).
double nanosecondsToSeconds(std::int64_t t_ns);

class AslDataset {
 public:
  // `dir` holds cam0/, cam1/, imu0/, ... directly or under mav0/ (EuRoC). Throws mvp::Error naming the
  // file and line on a missing or malformed CSV, a timestamp not after the previous one, or a listed
  // image that does not exist.
  static AslDataset open(const std::string& dir);

  // The folder holding cam0/ and imu0/ (dir or dir/mav0).
  const std::string& root() const { return root_; }
  // cam0, cam1, ... folders that exist, consecutive from cam0.
  std::size_t cameraCount() const { return images_.size(); }
  const std::vector<ImageRecord>& images(std::size_t cam) const;
  // Timestamps in seconds (t_ns * 1e-9).
  const std::vector<ImuSample>& imu() const { return imu_; }

  // 8-bit grayscale. Throws mvp::Error naming the file when it cannot be decoded; callers skip the frame.
  cv::Mat loadImage(std::size_t cam, std::size_t index) const;

  // root/relative if it exists, else (for a dir/mav0 layout) dir/relative if it exists, else empty.
  // For floorplan.png, init_pose.tum, groundtruth.tum, walls_gt.json, ...
  std::string path(const std::string& relative) const;
  // The calib folder found as path("calib") does, or empty.
  std::string calibDir() const;

 private:
  AslDataset() = default;

  std::string root_;
  std::string outer_dir_;  // the folder given to open(); equals root_ unless the layout is dir/mav0
  std::vector<std::vector<ImageRecord>> images_;
  std::vector<ImuSample> imu_;
};

}  // namespace mvp
