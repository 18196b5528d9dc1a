#include <gtest/gtest.h>

#include "core/camera/camera_factory.hpp"
#include "core/rig.hpp"

namespace mvp {
namespace {

RigCamera camera(const std::string& distortion_model, const std::vector<double>& distortion) {
  RigCamera camera;
  camera.name = "cam0";
  camera.model = makeCameraModel("pinhole", distortion_model, {461.6, 459.7, 732.9, 720.5}, distortion, 1472, 1440);
  camera.T_imu_cam = SE3(Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5), Eigen::Vector3d(-0.0146, -0.0117, 0.0203));
  camera.valid_mask = cv::Mat(1440, 1472, CV_8UC1, cv::Scalar(0));
  camera.valid_mask(cv::Rect(0, 0, 10, 10)).setTo(255);
  return camera;
}

// A point seen by the raw camera at (u, v) is seen at (W-1-u, H-1-v) by the rotated one.
void expectMirroredPixels(const RigCamera& raw) {
  RigCamera rotated = raw;
  rotateCamera180(&rotated);
  EXPECT_TRUE(rotated.rotate_180);
  for (const Eigen::Vector3d& p_cam : {Eigen::Vector3d(0.3, -0.2, 2.0), Eigen::Vector3d(-0.5, 0.4, 1.5),
                                       Eigen::Vector3d(0.1, 0.1, 3.0)}) {
    const Eigen::Vector3d p_imu = raw.T_imu_cam * p_cam;
    Eigen::Vector2d uv, uv_rotated;
    ASSERT_TRUE(raw.model->project(raw.T_imu_cam.inverse() * p_imu, &uv));
    ASSERT_TRUE(rotated.model->project(rotated.T_imu_cam.inverse() * p_imu, &uv_rotated));
    EXPECT_NEAR(uv_rotated.x(), 1471.0 - uv.x(), 1e-9);
    EXPECT_NEAR(uv_rotated.y(), 1439.0 - uv.y(), 1e-9);
  }
  EXPECT_EQ(rotated.valid_mask.at<std::uint8_t>(1439, 1471), 255);
  EXPECT_EQ(rotated.valid_mask.at<std::uint8_t>(0, 0), 0);
  RigCamera back = rotated;
  rotateCamera180(&back);
  EXPECT_FALSE(back.rotate_180);
  EXPECT_LT((back.T_imu_cam.matrix() - raw.T_imu_cam.matrix()).norm(), 1e-12);
}

TEST(RigRotation, KannalaBrandtCameraMirrorsPixels) {
  expectMirroredPixels(camera("equidistant", {0.034429, -0.021555, 0.0031293, -0.00053570}));
}

TEST(RigRotation, RadtanCameraMirrorsPixelsWithTangentialTerms) {
  expectMirroredPixels(camera("radtan", {-0.28, 0.07, 0.002, -0.001}));
}

}  // namespace
}  // namespace mvp
