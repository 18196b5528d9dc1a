#pragma once
// The simulated rig: the real (or the repository's own) Kalibr calibration scaled to the rendered
// resolution, with validity masks, and its Kalibr files for the dataset's calib/ folder.
#include <string>

#include "core/rig.hpp"

namespace mvp::sim {

struct SimRig {
  Rig rig;                 // scaled cameras (Kannala-Brandt), masks 255 = valid at the scaled size
  double scale = 0.5;
};

// Loads `imucam_path` + `imu_path` (Kalibr), masks from `mask_dir` (empty: beside the imucam file), then
// scales every camera by `scale`. A camera without a mask file gets one computed from its model: valid
// where the ray is at most `mask_fov_deg` / 2 off-axis and inside the image.
SimRig loadSimRig(const std::string& imucam_path, const std::string& imu_path, const std::string& mask_dir,
                  double scale, double mask_fov_deg = 200.0);

// Writes kalibr_imucam_chain.yaml, kalibr_imu_chain.yaml and mask_cam<i>.png (0 = valid, the Hilti
// convention) into `calib_dir`, so that loadKalibrRig reads back exactly this rig.
void writeKalibrCalibration(const Rig& rig, const std::string& calib_dir);

}  // namespace mvp::sim
