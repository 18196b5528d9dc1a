#include "core/camera/camera_factory.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "core/config/yaml_file.hpp"
#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

const std::vector<double> kIntrinsics{461.6, 459.7, 732.9, 720.5};
const std::vector<double> kFour{0.0344, -0.0216, 0.00313, -0.000536};

// The factory's error for these arguments; fails the test when it does not throw.
Error factoryError(const std::string& camera_model, const std::string& distortion_model,
                   const std::vector<double>& intrinsics, const std::vector<double>& distortion, int width = 1472,
                   int height = 1440) {
  try {
    makeCameraModel(camera_model, distortion_model, intrinsics, distortion, width, height);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << camera_model << " / " << distortion_model;
  return Error("", "", "");
}

TEST(CameraFactory, EquidistantIsKannalaBrandt) {
  const auto camera = makeCameraModel("pinhole", "equidistant", kIntrinsics, kFour, 1472, 1440);
  EXPECT_EQ(camera->modelName(), "kannala_brandt");
  const std::vector<double> expected{461.6, 459.7, 732.9, 720.5, 0.0344, -0.0216, 0.00313, -0.000536};
  EXPECT_EQ(camera->parameters(), expected);
  EXPECT_EQ(camera->width(), 1472);
  EXPECT_EQ(camera->height(), 1440);
  EXPECT_GT(camera->maxIncidenceAngle(), std::numbers::pi / 2);
}

TEST(CameraFactory, RadtanUnderBothNamesIsPinholeRadtan) {
  for (const char* name : {"radtan", "radial-tangential"}) {
    const auto camera = makeCameraModel("pinhole", name, {458.654, 457.296, 367.215, 248.375},
                                        {-0.283, 0.074, 0.0002, 1.8e-05}, 752, 480);
    EXPECT_EQ(camera->modelName(), "pinhole_radtan") << name;
    EXPECT_DOUBLE_EQ(camera->parameters().at(4), -0.283);
  }
}

TEST(CameraFactory, NoneIsUndistortedPinhole) {
  for (const std::vector<double>& distortion : {std::vector<double>{}, std::vector<double>{0, 0, 0, 0}}) {
    const auto camera = makeCameraModel("pinhole", "none", {400, 400, 320, 240}, distortion, 640, 480);
    EXPECT_EQ(camera->modelName(), "pinhole_radtan");
    const std::vector<double> expected{400, 400, 320, 240, 0, 0, 0, 0};
    EXPECT_EQ(camera->parameters(), expected);
    Eigen::Vector2d uv;
    ASSERT_TRUE(camera->project(Eigen::Vector3d(0.5, -0.25, 1.0), &uv));
    EXPECT_LT((uv - Eigen::Vector2d(520, 140)).norm(), 1e-12);
  }
}

TEST(CameraFactory, UnknownNamesListWhatIsSupported) {
  for (const Error& e : {factoryError("omni", "radtan", kIntrinsics, kFour),
                         factoryError("eucm", "none", kIntrinsics, {}),
                         factoryError("pinhole", "fov", kIntrinsics, {0.9})}) {
    EXPECT_EQ(e.source(), "camera model");
    EXPECT_TRUE(e.location().empty());
    EXPECT_NE(e.reason().find("unknown"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("equidistant"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("radtan"), std::string::npos) << e.what();
  }
}

TEST(CameraFactory, WrongParameterCountsThrow) {
  const Error short_intrinsics = factoryError("pinhole", "equidistant", {461.6, 459.7, 732.9}, kFour);
  EXPECT_NE(short_intrinsics.reason().find("4 values, got 3"), std::string::npos) << short_intrinsics.what();
  const Error long_distortion = factoryError("pinhole", "equidistant", kIntrinsics, {0.1, 0, 0, 0, 0});
  EXPECT_NE(long_distortion.reason().find("got 5"), std::string::npos) << long_distortion.what();
  const Error radtan_with_k3 = factoryError("pinhole", "radtan", kIntrinsics, {0.1, 0.01, 0, 0, 0.001});
  EXPECT_NE(radtan_with_k3.reason().find("k1, k2, p1, p2"), std::string::npos) << radtan_with_k3.what();
  const Error none_with_values = factoryError("pinhole", "none", kIntrinsics, {0.1, 0, 0, 0});
  EXPECT_NE(none_with_values.reason().find("'none'"), std::string::npos) << none_with_values.what();
}

TEST(CameraFactory, InvalidValuesThrow) {
  EXPECT_NE(factoryError("pinhole", "equidistant", {-461.6, 459.7, 732.9, 720.5}, kFour).reason().find("positive"),
            std::string::npos);
  EXPECT_NE(factoryError("pinhole", "equidistant", kIntrinsics, kFour, 0, 1440).reason().find("resolution"),
            std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(factoryError("pinhole", "radtan", kIntrinsics, {nan, 0, 0, 0}).reason().find("not finite"),
            std::string::npos);
}

TEST(CameraFactory, RealHiltiCamchainGivesWideKannalaBrandtCameras) {
  MVP_SHARED_DATA_OR_SKIP(path, "hilti2026/calibration/kalibr_imucam_chain.yaml");
  const YAML::Node chain = loadYamlFile(path);
  for (const char* name : {"cam0", "cam1"}) {
    const YAML::Node cam = chain[name];
    const std::vector<int> resolution = cam["resolution"].as<std::vector<int>>();
    const auto camera = makeCameraModel(cam["camera_model"].as<std::string>(), cam["distortion_model"].as<std::string>(),
                                        cam["intrinsics"].as<std::vector<double>>(),
                                        cam["distortion_coeffs"].as<std::vector<double>>(), resolution.at(0),
                                        resolution.at(1));
    EXPECT_EQ(camera->modelName(), "kannala_brandt") << name;
    EXPECT_GT(camera->maxIncidenceAngle(), 100.0 * std::numbers::pi / 180.0) << name;
  }
}

}  // namespace
}  // namespace mvp
