#include "sim/sim_rig.hpp"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/camera/camera_factory.hpp"
#include "core/error.hpp"
#include "core/io/json_file.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

// Pixel centres map as (u + 0.5) * s - 0.5 when an image is resized by s.
std::shared_ptr<const CameraModel> scaledModel(const CameraModel& model, double scale, int width, int height) {
  if (model.modelName() != "kannala_brandt") {
    throw Error("simulator rig", "", "the simulator renders Kannala-Brandt cameras only, got " + model.modelName());
  }
  const std::vector<double> p = model.parameters();
  const std::vector<double> intrinsics{p[0] * scale, p[1] * scale, (p[2] + 0.5) * scale - 0.5,
                                       (p[3] + 0.5) * scale - 0.5};
  return makeCameraModel("pinhole", "equidistant", intrinsics, {p[4], p[5], p[6], p[7]}, width, height);
}

cv::Mat modelMask(const CameraModel& model, double fov_deg) {
  cv::Mat mask(model.height(), model.width(), CV_8UC1, cv::Scalar(0));
  const double max_angle = 0.5 * fov_deg * M_PI / 180.0;
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      Eigen::Vector3d bearing;
      if (model.unproject({u, v}, &bearing) && std::acos(std::clamp(bearing.z(), -1.0, 1.0)) <= max_angle) {
        mask.at<unsigned char>(v, u) = 255;
      }
    }
  }
  return mask;
}

std::string matrixRows(const Eigen::Matrix4d& T) {
  std::ostringstream out;
  out.precision(17);
  for (int r = 0; r < 4; ++r) {
    out << "    - [" << T(r, 0) << ", " << T(r, 1) << ", " << T(r, 2) << ", " << T(r, 3) << "]\n";
  }
  return out.str();
}

}  // namespace

SimRig loadSimRig(const std::string& imucam_path, const std::string& imu_path, const std::string& mask_dir,
                  double scale, double mask_fov_deg) {
  if (!(scale > 0.05 && scale <= 1.0)) throw Error(imucam_path, "", "resolution_scale must be in (0.05, 1]");
  const Rig full = loadKalibrRig(imucam_path, imu_path, mask_dir);
  SimRig out;
  out.scale = scale;
  out.rig = full;
  for (RigCamera& camera : out.rig.cameras) {
    const int width = static_cast<int>(std::lround(camera.model->width() * scale));
    const int height = static_cast<int>(std::lround(camera.model->height() * scale));
    camera.model = scaledModel(*camera.model, scale, width, height);
    if (!camera.valid_mask.empty()) {
      cv::Mat resized;
      cv::resize(camera.valid_mask, resized, cv::Size(width, height), 0, 0, cv::INTER_AREA);
      camera.valid_mask = resized >= 128;
    } else {
      camera.valid_mask = modelMask(*camera.model, mask_fov_deg);
    }
  }
  return out;
}

void writeKalibrCalibration(const Rig& rig, const std::string& calib_dir) {
  fs::create_directories(calib_dir);
  std::ostringstream imucam;
  imucam.precision(17);
  imucam << "%YAML:1.0\n# written by mvp_slam simulate: the simulated rig at the rendered resolution\n";
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const RigCamera& camera = rig.cameras[i];
    const std::vector<double> p = camera.model->parameters();
    imucam << "cam" << i << ":\n  T_cam_imu:\n" << matrixRows(camera.T_imu_cam.inverse().matrix())
           << "  cam_overlaps: []\n  camera_model: pinhole\n"
           << "  distortion_coeffs: [" << p[4] << ", " << p[5] << ", " << p[6] << ", " << p[7] << "]\n"
           << "  distortion_model: equidistant\n"
           << "  intrinsics: [" << p[0] << ", " << p[1] << ", " << p[2] << ", " << p[3] << "]\n"
           << "  resolution: [" << camera.model->width() << ", " << camera.model->height() << "]\n"
           << "  rostopic: /" << camera.name << "/image_raw\n"
           << "  timeshift_cam_imu: " << camera.time_shift_s << "\n";
    if (!camera.valid_mask.empty()) {
      cv::Mat hilti_mask;
      cv::compare(camera.valid_mask, 128, hilti_mask, cv::CMP_LT);  // 0 = valid, 255 = masked
      const std::string path = (fs::path(calib_dir) / ("mask_" + camera.name + ".png")).string();
      if (!cv::imwrite(path, hilti_mask)) throw Error(path, "", "cannot write the mask");
    }
  }
  writeTextFileAtomically((fs::path(calib_dir) / "kalibr_imucam_chain.yaml").string(), imucam.str());

  std::ostringstream imu;
  imu.precision(17);
  imu << "%YAML:1.0\n# written by mvp_slam simulate\nimu0:\n  T_i_b:\n" << matrixRows(rig.T_body_imu.inverse().matrix())
      << "  accelerometer_noise_density: " << rig.imu.accel_noise_density << "\n"
      << "  accelerometer_random_walk: " << rig.imu.accel_random_walk << "\n"
      << "  gyroscope_noise_density: " << rig.imu.gyro_noise_density << "\n"
      << "  gyroscope_random_walk: " << rig.imu.gyro_random_walk << "\n"
      << "  model: kalibr\n  rostopic: /imu/data_raw\n  time_offset: 0.0\n"
      << "  update_rate: " << rig.imu.rate_hz << "\n";
  writeTextFileAtomically((fs::path(calib_dir) / "kalibr_imu_chain.yaml").string(), imu.str());
}

}  // namespace mvp::sim
