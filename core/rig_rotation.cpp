#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/camera/camera_factory.hpp"
#include "core/error.hpp"
#include "core/rig.hpp"

namespace mvp {

// A pixel (u, v) of the raw image is (W-1-u, H-1-v) in the rotated one, and a ray (x, y, z) of the raw
// camera is (-x, -y, z) in the turned frame. The equidistant model is odd in (x, y), so only the
// principal point moves; radtan's tangential terms are even in (x, y), so p1 and p2 change sign.
void rotateCamera180(RigCamera* camera) {
  const CameraModel& model = *camera->model;
  std::vector<double> p = model.parameters();
  const int w = model.width();
  const int h = model.height();
  std::vector<double> intrinsics = {p[0], p[1], (w - 1) - p[2], (h - 1) - p[3]};
  std::vector<double> distortion(p.begin() + 4, p.end());
  std::string distortion_model;
  if (model.modelName() == "kannala_brandt") {
    distortion_model = "equidistant";
  } else if (model.modelName() == "pinhole_radtan") {
    distortion_model = "radtan";
    distortion[2] = -distortion[2];
    distortion[3] = -distortion[3];
  } else {
    throw Error(camera->name, "", "cannot rotate a " + model.modelName() + " camera by 180 degrees");
  }
  camera->model = makeCameraModel("pinhole", distortion_model, intrinsics, distortion, w, h);
  const Eigen::Matrix3d half_turn = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  camera->T_imu_cam = camera->T_imu_cam * SE3(half_turn, Eigen::Vector3d::Zero());
  if (!camera->valid_mask.empty()) cv::rotate(camera->valid_mask, camera->valid_mask, cv::ROTATE_180);
  camera->rotate_180 = !camera->rotate_180;
}

}  // namespace mvp
