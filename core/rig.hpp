#pragma once
// The sensor rig: N cameras, each with its model, extrinsics T_imu_cam (maps camera points into the IMU
// frame; Kalibr's T_cam_imu is its inverse), time shift and validity mask, plus the IMU noise.
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/camera_model.hpp"
#include "core/geometry/se3.hpp"
#include "core/imu.hpp"

namespace mvp {

struct RigCamera {
  std::string name;                    // "cam0", "cam1", ...
  std::shared_ptr<const CameraModel> model;
  SE3 T_imu_cam;
  // Kalibr timeshift_cam_imu: t_imu = t_cam + time_shift_s.
  double time_shift_s = 0.0;
  // 255 = valid pixel, 0 = masked, same size as the image; empty when the whole image is valid.
  // (The Hilti files store the opposite convention; the loader converts.)
  cv::Mat valid_mask;
  // The run rotates this camera's images by 180 degrees on load (sensors mounted upside down) and the
  // calibration above already describes the rotated images (see rotateCamera180).
  bool rotate_180 = false;
};

struct Rig {
  std::vector<RigCamera> cameras;
  ImuNoise imu;
  // T_body_imu: the body frame of trajectories is the IMU frame unless a loader says otherwise.
  SE3 T_body_imu;

  const RigCamera& camera(std::size_t index) const;
};

// The same camera for images rotated by 180 degrees: principal point mirrored, the camera frame turned
// half a revolution about its optical axis, the mask rotated. Kannala-Brandt and pinhole-radtan only.
void rotateCamera180(RigCamera* camera);

// Kalibr (OpenVINS layout, as the Hilti files): `imucam_path` is kalibr_imucam_chain.yaml, `imu_path`
// kalibr_imu_chain.yaml. Masks named mask_cam<i>.png beside the imucam file are loaded when present
// (`mask_dir` overrides where to look; empty means beside the imucam file).
Rig loadKalibrRig(const std::string& imucam_path, const std::string& imu_path,
                  const std::string& mask_dir = "");

// EuRoC/ASL: mav0/cam<i>/sensor.yaml and mav0/imu0/sensor.yaml (T_BS per sensor).
Rig loadEurocRig(const std::string& mav0_dir);

}  // namespace mvp
