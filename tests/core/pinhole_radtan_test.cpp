#include "core/camera/pinhole_radtan.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/config/yaml_file.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// EuRoC V1_01 cam0, embedded so the model is tested without the shared data.
PinholeRadtan eurocCam0() {
  return PinholeRadtan(752, 480, {458.654, 457.296, 367.215, 248.375},
                       {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05});
}

Eigen::Matrix<double, 2, 3> numericalJacobian(const CameraModel& camera, const Eigen::Vector3d& p) {
  const double h = 1e-6 * std::max(1.0, p.norm());
  Eigen::Matrix<double, 2, 3> J;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(i);
    Eigen::Vector2d plus, minus;
    EXPECT_TRUE(camera.project(p + d, &plus));
    EXPECT_TRUE(camera.project(p - d, &minus));
    J.col(i) = (plus - minus) / (2.0 * h);
  }
  return J;
}

// Every pixel of the image (on a grid) unprojects, and projects back to itself.
void expectPixelRoundTripOverImage(const CameraModel& camera) {
  for (double v = 0.0; v <= camera.height() - 1.0; v += 0.25 * (camera.height() - 1.0) / 20.0) {
    for (double u = 0.0; u <= camera.width() - 1.0; u += 0.25 * (camera.width() - 1.0) / 20.0) {
      const Eigen::Vector2d uv(u, v);
      Eigen::Vector3d bearing;
      ASSERT_TRUE(camera.unproject(uv, &bearing)) << uv.transpose();
      EXPECT_NEAR(bearing.norm(), 1.0, 1e-14);
      Eigen::Vector2d back;
      ASSERT_TRUE(camera.project(bearing, &back)) << uv.transpose();
      EXPECT_LT((back - uv).norm(), 1e-6) << uv.transpose();
    }
  }
}

TEST(PinholeRadtan, PixelRoundTripOverTheImage) { expectPixelRoundTripOverImage(eurocCam0()); }

TEST(PinholeRadtan, BearingRoundTripOverTheFieldOfView) {
  const PinholeRadtan camera = eurocCam0();
  for (double theta_deg : {0.0, 5.0, 20.0, 40.0, 55.0, 60.0}) {
    for (double azimuth_deg = 0.0; azimuth_deg < 360.0; azimuth_deg += 15.0) {
      const double theta = theta_deg * kDegree;
      const double azimuth = azimuth_deg * kDegree;
      const Eigen::Vector3d bearing(std::sin(theta) * std::cos(azimuth), std::sin(theta) * std::sin(azimuth),
                                    std::cos(theta));
      Eigen::Vector2d uv;
      ASSERT_TRUE(camera.project(bearing, &uv));
      Eigen::Vector3d back;
      ASSERT_TRUE(camera.unproject(uv, &back)) << theta_deg << " deg";
      EXPECT_LT(std::atan2(back.cross(bearing).norm(), back.dot(bearing)), 1e-10) << theta_deg << " deg";
    }
  }
}

TEST(PinholeRadtan, JacobianMatchesCentralDifferences) {
  const PinholeRadtan camera = eurocCam0();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.3, -0.2, 2.0),
                                   Eigen::Vector3d(-1.5, 0.8, 2.5), Eigen::Vector3d(0.9, 0.9, 1.0)}) {
    Eigen::Vector2d uv;
    Eigen::Matrix<double, 2, 3> J;
    ASSERT_TRUE(camera.project(p, &uv, &J));
    EXPECT_LT((J - numericalJacobian(camera, p)).norm(), 1e-6 * J.norm()) << p.transpose();
  }
}

TEST(PinholeRadtan, DistortionJacobianMatchesCentralDifferences) {
  const PinholeRadtan camera(640, 480, {400, 400, 320, 240}, {-0.2, 0.05, 0.003, -0.002});
  const Eigen::Vector2d xy(0.4, -0.3);
  Eigen::Matrix2d J;
  camera.distort(xy, &J);
  const double h = 1e-7;
  Eigen::Matrix2d J_numerical;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d d = h * Eigen::Vector2d::Unit(i);
    J_numerical.col(i) = (camera.distort(xy + d) - camera.distort(xy - d)) / (2.0 * h);
  }
  EXPECT_LT((J - J_numerical).norm(), 1e-8);
}

TEST(PinholeRadtan, PointsBehindOrBesideTheCameraAreRejected) {
  const PinholeRadtan camera = eurocCam0();
  Eigen::Vector2d uv;
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0, 0, -1), &uv));
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0.1, 0.2, -0.5), &uv));
  EXPECT_FALSE(camera.project(Eigen::Vector3d(1, 0, 0), &uv));
  EXPECT_FALSE(camera.project(Eigen::Vector3d::Zero(), &uv));
}

TEST(PinholeRadtan, FieldOfViewEndsWhereRadialDistortionTurns) {
  // r (1 - 0.3 r^2) turns at r = sqrt(1 / 0.9).
  const PinholeRadtan camera(640, 480, {300, 300, 320, 240}, {-0.3, 0, 0, 0});
  EXPECT_NEAR(camera.maxIncidenceAngle(), std::atan(std::sqrt(1.0 / 0.9)), 1e-12);
  Eigen::Vector2d uv;
  EXPECT_FALSE(camera.project(Eigen::Vector3d(1.1, 0, 1), &uv));
  // A pixel beyond the largest distorted radius has no ray.
  Eigen::Vector3d bearing;
  EXPECT_FALSE(camera.unproject(Eigen::Vector2d(320 + 300 * 0.75, 240), &bearing));
}

TEST(PinholeRadtan, FieldOfViewStaysBelow90Degrees) {
  const PinholeRadtan undistorted(640, 480, {300, 300, 320, 240}, {0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(undistorted.maxIncidenceAngle(), PinholeRadtan::kWidestIncidence);
  EXPECT_LT(PinholeRadtan::kWidestIncidence, 90.0 * kDegree);
  const PinholeRadtan capped(640, 480, {300, 300, 320, 240}, {0, 0, 0, 0}, 30.0 * kDegree);
  EXPECT_DOUBLE_EQ(capped.maxIncidenceAngle(), 30.0 * kDegree);
  Eigen::Vector2d uv;
  EXPECT_FALSE(capped.project(Eigen::Vector3d(std::tan(31.0 * kDegree), 0, 1), &uv));
}

TEST(PinholeRadtan, ParametersAndClone) {
  const PinholeRadtan camera = eurocCam0();
  const std::vector<double> expected{458.654, 457.296, 367.215, 248.375, -0.28340811, 0.07395907, 0.00019359, 1.76187114e-05};
  EXPECT_EQ(camera.parameters(), expected);
  const std::unique_ptr<CameraModel> copy = camera.clone();
  EXPECT_EQ(copy->modelName(), "pinhole_radtan");
  EXPECT_EQ(copy->parameters(), expected);
  EXPECT_EQ(copy->height(), 480);
}

TEST(PinholeRadtan, RealEurocCalibrationRoundTripsOverTheImage) {
  MVP_SHARED_DATA_OR_SKIP(path, "euroc-v101-micro/mav0/cam0/sensor.yaml");
  const YAML::Node sensor = loadYamlFile(path);
  ASSERT_EQ(sensor["distortion_model"].as<std::string>(), "radial-tangential");
  const std::vector<double> intrinsics = sensor["intrinsics"].as<std::vector<double>>();
  const std::vector<double> d = sensor["distortion_coefficients"].as<std::vector<double>>();
  const std::vector<int> resolution = sensor["resolution"].as<std::vector<int>>();
  ASSERT_EQ(intrinsics.size(), 4u);
  ASSERT_EQ(d.size(), 4u);
  const PinholeRadtan camera(resolution.at(0), resolution.at(1),
                             {intrinsics[0], intrinsics[1], intrinsics[2], intrinsics[3]}, {d[0], d[1], d[2], d[3]});
  expectPixelRoundTripOverImage(camera);
}

}  // namespace
}  // namespace mvp
