#include "core/camera/kannala_brandt.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <numbers>

#include "core/config/yaml_file.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

// The Hilti 2026 cam0 calibration, so the beyond-90-degree behaviour is tested without the shared data.
KannalaBrandt hiltiCam0() {
  return KannalaBrandt(1472, 1440, {461.6398879418857, 459.7153043295965, 732.9460954720965, 720.5410566713475},
                       {0.03442918444998219, -0.02155491263917851, 0.0031292637056308044, -0.0005356957576266091});
}

Eigen::Vector3d bearingAt(double theta, double azimuth) {
  return Eigen::Vector3d(std::sin(theta) * std::cos(azimuth), std::sin(theta) * std::sin(azimuth), std::cos(theta));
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

// Pixel -> bearing -> pixel and bearing -> pixel -> bearing on a ring of rays at `theta` off-axis.
// Where the polynomial flattens at the edge the bearing is ill-conditioned, hence the tolerance.
void expectRoundTripsAt(const CameraModel& camera, double theta, double bearing_tolerance = 1e-10) {
  for (int i = 0; i < 72; ++i) {
    const Eigen::Vector3d bearing = bearingAt(theta, i * 5.0 * kDegree);
    Eigen::Vector2d uv;
    ASSERT_TRUE(camera.project(bearing, &uv)) << "theta " << theta / kDegree << " deg";
    Eigen::Vector3d back;
    ASSERT_TRUE(camera.unproject(uv, &back));
    EXPECT_LT(std::atan2(back.cross(bearing).norm(), back.dot(bearing)), bearing_tolerance);
    EXPECT_NEAR(back.norm(), 1.0, 1e-14);
    Eigen::Vector2d uv_again;
    ASSERT_TRUE(camera.project(back, &uv_again));
    EXPECT_LT((uv_again - uv).norm(), 1e-6) << "theta " << theta / kDegree << " deg";
  }
}

TEST(KannalaBrandt, HiltiCam0ParametersReachBeyond100Degrees) {
  const KannalaBrandt camera = hiltiCam0();
  EXPECT_GT(camera.maxIncidenceAngle(), 100.0 * kDegree);
  EXPECT_LE(camera.maxIncidenceAngle(), kPi);
  expectRoundTripsAt(camera, 95.0 * kDegree);
  expectRoundTripsAt(camera, 100.0 * kDegree);
}

TEST(KannalaBrandt, BearingRoundTripUpToTheEdgeOfTheFieldOfView) {
  const KannalaBrandt camera = hiltiCam0();
  for (double fraction : {0.0, 1e-9, 0.01, 0.2, 0.5, 0.8, 0.95, 0.999, 0.9999}) {
    expectRoundTripsAt(camera, fraction * camera.maxIncidenceAngle());
  }
  expectRoundTripsAt(camera, (1.0 - 1e-9) * camera.maxIncidenceAngle(), 1e-6);
  expectRoundTripsAt(camera, camera.maxIncidenceAngle(), 1e-6);
}

TEST(KannalaBrandt, PixelRoundTripOverTheImage) {
  const KannalaBrandt camera = hiltiCam0();
  const double max_theta_d = camera.distortedAngle(camera.maxIncidenceAngle());
  int unprojected = 0;
  for (double v = 0.0; v < camera.height(); v += 15.5) {
    for (double u = 0.0; u < camera.width(); u += 15.5) {
      const Eigen::Vector2d uv(u, v);
      Eigen::Vector3d bearing;
      const bool ok = camera.unproject(uv, &bearing);
      const double theta_d = std::hypot((u - 732.9460954720965) / 461.6398879418857,
                                        (v - 720.5410566713475) / 459.7153043295965);
      // Every pixel inside the valid circle has a ray; none beyond it does.
      ASSERT_EQ(ok, theta_d <= max_theta_d) << uv.transpose();
      if (!ok) continue;
      ++unprojected;
      Eigen::Vector2d back;
      ASSERT_TRUE(camera.project(bearing, &back));
      EXPECT_LT((back - uv).norm(), 1e-6) << uv.transpose();
    }
  }
  EXPECT_GT(unprojected, 5000);
}

TEST(KannalaBrandt, JacobianMatchesCentralDifferences) {
  const KannalaBrandt camera = hiltiCam0();
  for (double theta_deg : {0.5, 10.0, 45.0, 89.0, 90.0, 91.0, 100.0, 105.0}) {
    for (double azimuth_deg : {0.0, 33.0, 130.0, 250.0}) {
      const Eigen::Vector3d p = 2.5 * bearingAt(theta_deg * kDegree, azimuth_deg * kDegree);
      Eigen::Vector2d uv;
      Eigen::Matrix<double, 2, 3> J;
      ASSERT_TRUE(camera.project(p, &uv, &J));
      const Eigen::Matrix<double, 2, 3> J_numerical = numericalJacobian(camera, p);
      EXPECT_LT((J - J_numerical).norm(), 1e-6 * J.norm()) << theta_deg << " deg, azimuth " << azimuth_deg;
    }
  }
}

TEST(KannalaBrandt, JacobianOnAndNearTheOpticalAxisIsTheLimit) {
  const KannalaBrandt camera = hiltiCam0();
  for (double r : {0.0, 1e-14, 1e-11, 1e-9, 1e-6, 1e-3}) {
    const Eigen::Vector3d p(r, -0.5 * r, 2.0);
    Eigen::Vector2d uv;
    Eigen::Matrix<double, 2, 3> J;
    ASSERT_TRUE(camera.project(p, &uv, &J));
    EXPECT_LT((J - numericalJacobian(camera, p)).norm(), 1e-6 * J.norm()) << "r " << r;
  }
  Eigen::Vector2d uv;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(0, 0, 3), &uv));
  EXPECT_LT((uv - Eigen::Vector2d(732.9460954720965, 720.5410566713475)).norm(), 1e-12);
}

TEST(KannalaBrandt, ProjectionIsScaleInvariant) {
  const KannalaBrandt camera = hiltiCam0();
  const Eigen::Vector3d p(0.4, -1.0, -0.1);  // behind the image plane, inside the field of view
  Eigen::Vector2d near_uv, far_uv;
  ASSERT_TRUE(camera.project(p, &near_uv));
  ASSERT_TRUE(camera.project(40.0 * p, &far_uv));
  EXPECT_LT((near_uv - far_uv).norm(), 1e-9);
}

TEST(KannalaBrandt, RejectsRaysOutsideTheFieldOfView) {
  const KannalaBrandt camera = hiltiCam0();
  Eigen::Vector2d uv;
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0, 0, -1), &uv));
  EXPECT_FALSE(camera.project(Eigen::Vector3d::Zero(), &uv));
  EXPECT_FALSE(camera.project(bearingAt(camera.maxIncidenceAngle() + 1e-6, 0.3), &uv));
  Eigen::Vector3d bearing;
  const double beyond = 1.001 * camera.distortedAngle(camera.maxIncidenceAngle());
  EXPECT_FALSE(camera.unproject(Eigen::Vector2d(732.9460954720965 + 461.6398879418857 * beyond, 720.5410566713475),
                                &bearing));
}

TEST(KannalaBrandt, FieldOfViewEndsWhereThePolynomialTurns) {
  // theta (1 - 0.1 theta^2) turns at theta = sqrt(1 / 0.3).
  const KannalaBrandt camera(640, 480, {300, 300, 320, 240}, {-0.1, 0, 0, 0});
  EXPECT_NEAR(camera.maxIncidenceAngle(), std::sqrt(1.0 / 0.3), 1e-12);
  EXPECT_GT(camera.distortedAngleDerivative(camera.maxIncidenceAngle() - 1e-6), 0.0);
  // Right at the turning point Newton has no slope; the bisection fallback still converges.
  Eigen::Vector2d uv;
  ASSERT_TRUE(camera.project(bearingAt(camera.maxIncidenceAngle(), 0.0), &uv));
  Eigen::Vector3d bearing;
  ASSERT_TRUE(camera.unproject(uv, &bearing));
  EXPECT_NEAR(std::acos(bearing.z()), camera.maxIncidenceAngle(), 1e-6);
}

TEST(KannalaBrandt, WithoutDistortionTheFieldOfViewIsTheWholeSphere) {
  const KannalaBrandt camera(640, 480, {300, 300, 320, 240}, {0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(camera.maxIncidenceAngle(), kPi);
  expectRoundTripsAt(camera, 170.0 * kDegree);
}

TEST(KannalaBrandt, ExplicitCapNarrowsTheFieldOfView) {
  const KannalaBrandt camera(1472, 1440, {461.6, 459.7, 732.9, 720.5}, {0.0344, -0.0216, 0.00313, -0.000536},
                             95.0 * kDegree);
  EXPECT_DOUBLE_EQ(camera.maxIncidenceAngle(), 95.0 * kDegree);
  Eigen::Vector2d uv;
  EXPECT_TRUE(camera.project(bearingAt(94.9 * kDegree, 1.0), &uv));
  EXPECT_FALSE(camera.project(bearingAt(95.1 * kDegree, 1.0), &uv));
}

TEST(KannalaBrandt, ParametersAndCloneKeepTheModel) {
  const KannalaBrandt camera = hiltiCam0();
  const std::vector<double> parameters = camera.parameters();
  ASSERT_EQ(parameters.size(), 8u);
  EXPECT_DOUBLE_EQ(parameters[0], 461.6398879418857);
  EXPECT_DOUBLE_EQ(parameters[7], -0.0005356957576266091);
  const std::unique_ptr<CameraModel> copy = camera.clone();
  EXPECT_EQ(copy->modelName(), "kannala_brandt");
  EXPECT_EQ(copy->parameters(), parameters);
  EXPECT_EQ(copy->width(), 1472);
  EXPECT_DOUBLE_EQ(copy->maxIncidenceAngle(), camera.maxIncidenceAngle());
}

std::vector<double> doubles(const YAML::Node& node) { return node.as<std::vector<double>>(); }

KannalaBrandt fromCamchain(const YAML::Node& camera) {
  const std::vector<double> intrinsics = doubles(camera["intrinsics"]);
  const std::vector<double> k = doubles(camera["distortion_coeffs"]);
  const std::vector<int> resolution = camera["resolution"].as<std::vector<int>>();
  EXPECT_EQ(camera["distortion_model"].as<std::string>(), "equidistant");
  return KannalaBrandt(resolution.at(0), resolution.at(1), {intrinsics.at(0), intrinsics.at(1), intrinsics.at(2), intrinsics.at(3)},
                       {k.at(0), k.at(1), k.at(2), k.at(3)});
}

TEST(KannalaBrandt, RealHiltiCalibrationRoundTripsAt95And100Degrees) {
  MVP_SHARED_DATA_OR_SKIP(path, "hilti2026/calibration/kalibr_imucam_chain.yaml");
  const YAML::Node chain = loadYamlFile(path);
  for (const char* name : {"cam0", "cam1"}) {
    SCOPED_TRACE(name);
    const KannalaBrandt camera = fromCamchain(chain[name]);
    std::cout << name << " maxIncidenceAngle = " << camera.maxIncidenceAngle() / kDegree << " deg\n";
    EXPECT_GT(camera.maxIncidenceAngle(), 100.0 * kDegree);
    expectRoundTripsAt(camera, 95.0 * kDegree);
    expectRoundTripsAt(camera, 100.0 * kDegree);
  }
}

}  // namespace
}  // namespace mvp
