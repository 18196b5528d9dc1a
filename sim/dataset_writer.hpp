#pragma once
// Writes a simulated sequence as a dataset folder of the ASL contract (docs/datasets.md): cam<i>/data.csv
// and data/<ns>.png, optional cam<i>/labels/<ns>.png, imu0/data.csv at full precision.
#include <cstdint>
#include <fstream>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/imu.hpp"

namespace mvp::sim {

// Seconds to integer nanoseconds, rounded (the dataset clock).
std::int64_t toNanoseconds(double t);

class DatasetWriter {
 public:
  // Creates `dir` (which must not hold a dataset already unless `overwrite`) and the camera folders.
  DatasetWriter(std::string dir, std::size_t camera_count, bool overwrite = true);

  const std::string& dir() const { return dir_; }
  void writeImu(const std::vector<ImuSample>& samples) const;
  // One image (8-bit gray) of camera `cam`; `labels` (8-bit class ids) may be empty. Safe to call from
  // several threads for different frames; the CSV rows are written by finish().
  void writeFrame(std::size_t cam, std::int64_t t_ns, const cv::Mat& image, const cv::Mat& labels) const;
  // Writes cam<i>/data.csv for frames t_ns (the same stamps for every camera).
  void finish(const std::vector<std::int64_t>& frame_stamps_ns) const;

 private:
  std::string dir_;
  std::size_t camera_count_;
};

}  // namespace mvp::sim
