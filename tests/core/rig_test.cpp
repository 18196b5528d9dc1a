#include "core/rig.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

// A small two-camera rig in the Hilti/Kalibr layout: back-to-back cameras looking along -y and +y of
// the IMU, exact rotations so that edits below are the only defects.
constexpr const char* kImucamText = R"(%YAML:1.0
cam0:
  T_cam_imu:
    - [0.0, 0.0, -1.0, 0.02]
    - [1.0, 0.0, 0.0, 0.014]
    - [0.0, -1.0, 0.0, -0.0118]
    - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: []
  camera_model: pinhole
  distortion_coeffs: [0.034, -0.021, 0.0031, -0.00053]
  distortion_model: equidistant
  intrinsics: [20.0, 20.0, 32.0, 24.0]
  resolution: [64, 48]
  rostopic: /cam0/image_raw
  timeshift_cam_imu: -0.0066
cam1:
  T_cam_imu:
    - [0.0, 0.0, 1.0, -0.02]
    - [1.0, 0.0, 0.0, 0.0146]
    - [0.0, 1.0, 0.0, -0.0284]
    - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: []
  camera_model: pinhole
  distortion_coeffs: [0.047, -0.046, 0.012, -0.0016]
  distortion_model: equidistant
  intrinsics: [21.0, 21.0, 32.0, 24.0]
  resolution: [64, 48]
  rostopic: /cam1/image_raw
  timeshift_cam_imu: -0.0065
)";

constexpr const char* kImuText = R"(%YAML:1.0
imu0:
  T_i_b:
    - [1.0, 0.0, 0.0, 0.0]
    - [0.0, 1.0, 0.0, 0.0]
    - [0.0, 0.0, 1.0, 0.0]
    - [0.0, 0.0, 0.0, 1.0]
  accelerometer_noise_density: 0.00285891188
  accelerometer_random_walk: 0.00130039805
  gyroscope_noise_density: 0.00047032046
  gyroscope_random_walk: 0.00036433633
  model: kalibr
  update_rate: 1000
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test text lacks: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Loads a Kalibr rig written to the scratch folder and returns the error text, failing when none.
std::string kalibrError(const std::string& imucam_text, const std::string& imu_text = kImuText) {
  const fs::path dir = test::scratchDir();
  const std::string imucam = writeFile(dir / "imucam.yaml", imucam_text);
  const std::string imu = writeFile(dir / "imu.yaml", imu_text);
  try {
    loadKalibrRig(imucam, imu);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "loadKalibrRig did not throw";
  return {};
}

::testing::AssertionResult names(const std::string& message, const std::string& file, const std::string& key) {
  if (message.find(file) != std::string::npos && message.find(key) != std::string::npos) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "'" << message << "' does not name " << file << " and " << key;
}

Eigen::Vector3d opticalAxisInImu(const RigCamera& camera) { return camera.T_imu_cam.rotation().col(2); }

TEST(KalibrRig, LoadsHiltiCalibration) {
  MVP_SHARED_DATA_OR_SKIP(dir, "hilti2026/calibration");
  const Rig rig = loadKalibrRig(dir + "/kalibr_imucam_chain.yaml", dir + "/kalibr_imu_chain.yaml");
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.camera(0).name, "cam0");
  EXPECT_EQ(rig.camera(1).name, "cam1");
  for (const RigCamera& camera : rig.cameras) {
    EXPECT_EQ(camera.model->modelName(), "kannala_brandt");
    EXPECT_EQ(camera.model->width(), 1472);
    EXPECT_EQ(camera.model->height(), 1440);
  }
  EXPECT_DOUBLE_EQ(rig.camera(0).time_shift_s, -0.006584760035932231);
  EXPECT_DOUBLE_EQ(rig.camera(1).time_shift_s, -0.006546655556020702);

  EXPECT_NEAR(rig.imu.accel_noise_density, 2.859e-3, 1e-6);
  EXPECT_NEAR(rig.imu.accel_random_walk, 1.300e-3, 1e-6);
  EXPECT_NEAR(rig.imu.gyro_noise_density, 4.703e-4, 1e-7);
  EXPECT_NEAR(rig.imu.gyro_random_walk, 3.643e-4, 1e-7);
  EXPECT_EQ(rig.imu.rate_hz, 1000.0);
  EXPECT_TRUE(rig.T_body_imu.matrix().isIdentity(1e-12));

  EXPECT_LT((rig.camera(0).T_imu_cam.translation() - Eigen::Vector3d(-0.0146, -0.0117, 0.0203)).norm(), 2e-4);
  EXPECT_LT((rig.camera(1).T_imu_cam.translation() - Eigen::Vector3d(-0.0143, 0.0284, 0.0202)).norm(), 2e-4);
  EXPECT_GT(opticalAxisInImu(rig.camera(0)).dot(-Eigen::Vector3d::UnitY()), 0.999);
  EXPECT_GT(opticalAxisInImu(rig.camera(1)).dot(Eigen::Vector3d::UnitY()), 0.999);
}

TEST(KalibrRig, HiltiMasksAreLoadedAsValidIs255) {
  MVP_SHARED_DATA_OR_SKIP(dir, "hilti2026/calibration");
  const Rig rig = loadKalibrRig(dir + "/kalibr_imucam_chain.yaml", dir + "/kalibr_imu_chain.yaml");
  for (std::size_t i = 0; i < 2; ++i) {
    const cv::Mat stored = cv::imread(dir + "/mask_cam" + std::to_string(i) + ".png", cv::IMREAD_UNCHANGED);
    const cv::Mat& valid = rig.camera(i).valid_mask;
    ASSERT_EQ(valid.type(), CV_8UC1);
    ASSERT_EQ(valid.cols, 1472);
    ASSERT_EQ(valid.rows, 1440);
    EXPECT_EQ(valid.at<std::uint8_t>(720, 736), 255);  // image centre sees
    EXPECT_EQ(valid.at<std::uint8_t>(0, 0), 0);        // corner is outside the lens circle
    cv::Mat expected;
    cv::compare(stored, 128, expected, cv::CMP_LT);
    EXPECT_EQ(cv::countNonZero(valid != expected), 0);
  }
}

TEST(KalibrRig, SyntheticRigHasExtrinsicsTimeShiftsAndIdentityBody) {
  const fs::path dir = test::scratchDir();
  const Rig rig = loadKalibrRig(writeFile(dir / "imucam.yaml", kImucamText), writeFile(dir / "imu.yaml", kImuText));
  ASSERT_EQ(rig.cameras.size(), 2u);
  // T_imu_cam = inv(T_cam_imu): the camera centre is -R^T t.
  EXPECT_TRUE(rig.camera(0).T_imu_cam.translation().isApprox(Eigen::Vector3d(-0.014, -0.0118, 0.02)));
  EXPECT_TRUE(opticalAxisInImu(rig.camera(0)).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(opticalAxisInImu(rig.camera(1)).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_EQ(rig.camera(1).time_shift_s, -0.0065);
  EXPECT_TRUE(rig.camera(0).valid_mask.empty());
  EXPECT_THROW(rig.camera(2), Error);
}

TEST(KalibrRig, MaskBesideTheFileOrInMaskDirIsInverted) {
  const fs::path dir = test::scratchDir();
  cv::Mat stored(48, 64, CV_8UC1, cv::Scalar(255));
  cv::circle(stored, {32, 24}, 20, cv::Scalar(0), cv::FILLED);
  fs::create_directories(dir / "masks");
  ASSERT_TRUE(cv::imwrite((dir / "masks" / "mask_cam1.png").string(), stored));
  const std::string imucam = writeFile(dir / "imucam.yaml", kImucamText);
  const std::string imu = writeFile(dir / "imu.yaml", kImuText);
  const Rig rig = loadKalibrRig(imucam, imu, (dir / "masks").string());
  EXPECT_TRUE(rig.camera(0).valid_mask.empty());
  ASSERT_FALSE(rig.camera(1).valid_mask.empty());
  EXPECT_EQ(rig.camera(1).valid_mask.at<std::uint8_t>(24, 32), 255);
  EXPECT_EQ(rig.camera(1).valid_mask.at<std::uint8_t>(0, 0), 0);

  fs::copy_file(dir / "masks" / "mask_cam1.png", dir / "mask_cam0.png");
  EXPECT_EQ(loadKalibrRig(imucam, imu).camera(0).valid_mask.at<std::uint8_t>(24, 32), 255);
}

TEST(KalibrRig, MaskOfWrongSizeNamesTheMask) {
  const fs::path dir = test::scratchDir();
  ASSERT_TRUE(cv::imwrite((dir / "mask_cam0.png").string(), cv::Mat(32, 32, CV_8UC1, cv::Scalar(0))));
  const std::string imucam = writeFile(dir / "imucam.yaml", kImucamText);
  try {
    loadKalibrRig(imucam, writeFile(dir / "imu.yaml", kImuText));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(names(e.what(), (dir / "mask_cam0.png").string(), "cam0.resolution"));
  }
}

TEST(KalibrRig, MissingKeyNamesFileAndKeyPath) {
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "  timeshift_cam_imu: -0.0065\n", "")), "imucam.yaml",
                    "key cam1.timeshift_cam_imu"));
  EXPECT_TRUE(names(kalibrError(kImucamText, replaced(kImuText, "  gyroscope_random_walk: 0.00036433633\n", "")),
                    "imu.yaml", "key imu0.gyroscope_random_walk"));
  EXPECT_TRUE(names(kalibrError(kImucamText, "%YAML:1.0\nimu1: {}\n"), "imu.yaml", "key imu0"));
}

TEST(KalibrRig, WrongMatrixShapeNamesTheMatrix) {
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "    - [0.0, 1.0, 0.0, -0.0284]\n", "")), "imucam.yaml",
                    "key cam1.T_cam_imu"));
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "[0.0, 1.0, 0.0, -0.0284]", "[0.0, 1.0, -0.0284]")),
                    "imucam.yaml", "key cam1.T_cam_imu"));
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "[0.0, 1.0, 0.0, -0.0284]", "[0.0, one, 0.0, -0.0284]")),
                    "imucam.yaml", "key cam1.T_cam_imu"));
}

TEST(KalibrRig, NonRigidRotationIsRejected) {
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "[1.0, 0.0, 0.0, 0.0146]", "[2.0, 0.0, 0.0, 0.0146]")),
                    "imucam.yaml", "key cam1.T_cam_imu"));
  // A reflection is orthonormal but not a rotation.
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "[1.0, 0.0, 0.0, 0.0146]", "[-1.0, 0.0, 0.0, 0.0146]")),
                    "imucam.yaml", "key cam1.T_cam_imu"));
  // The first bottom row in the text is cam0's.
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "[0.0, 0.0, 0.0, 1.0]", "[0.0, 0.0, 0.1, 1.0]")),
                    "imucam.yaml", "key cam0.T_cam_imu"));
}

TEST(KalibrRig, UnknownModelOrWrongTypeNamesTheCamera) {
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "distortion_model: equidistant", "distortion_model: no_such")),
                    "imucam.yaml", "key cam0"));
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "[20.0, 20.0, 32.0, 24.0]", "fast")), "imucam.yaml",
                    "key cam0.intrinsics"));
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "resolution: [64, 48]", "resolution: [64]")), "imucam.yaml",
                    "key cam0.resolution"));
}

TEST(KalibrRig, CameraBlocksMustBeConsecutive) {
  EXPECT_TRUE(names(kalibrError(replaced(kImucamText, "cam1:\n", "cam2:\n")), "imucam.yaml", "key cam1"));
  EXPECT_TRUE(names(kalibrError("%YAML:1.0\nimu0: {}\n"), "imucam.yaml", "key cam0"));
}

TEST(KalibrRig, MissingFileIsAnError) {
  const fs::path dir = test::scratchDir();
  try {
    loadKalibrRig((dir / "absent.yaml").string(), (dir / "absent_imu.yaml").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.source(), (dir / "absent.yaml").string());
  }
}

TEST(EurocRig, LoadsMicroSnippetCalibration) {
  MVP_SHARED_DATA_OR_SKIP(mav0, "euroc-v101-micro/mav0");
  const Rig rig = loadEurocRig(mav0);
  ASSERT_EQ(rig.cameras.size(), 2u);
  for (const RigCamera& camera : rig.cameras) {
    EXPECT_EQ(camera.model->modelName(), "pinhole_radtan");
    EXPECT_EQ(camera.model->width(), 752);
    EXPECT_EQ(camera.model->height(), 480);
    EXPECT_EQ(camera.time_shift_s, 0.0);
    EXPECT_TRUE(camera.valid_mask.empty());
  }
  const SE3 T_cam0_cam1 = rig.camera(0).T_imu_cam.inverse() * rig.camera(1).T_imu_cam;
  EXPECT_NEAR(T_cam0_cam1.translation().norm(), 0.110, 0.002);
  EXPECT_GT(std::abs(T_cam0_cam1.translation().x()), 0.109);  // a horizontal stereo pair
  // The IMU's T_BS is the identity, so T_imu_cam0 is cam0's T_BS.
  EXPECT_NEAR(rig.camera(0).T_imu_cam.translation().x(), -0.0216401454975, 1e-12);
  EXPECT_NEAR(rig.imu.gyro_noise_density, 1.6968e-04, 1e-12);
  EXPECT_NEAR(rig.imu.accel_random_walk, 3.0e-3, 1e-12);
  EXPECT_EQ(rig.imu.rate_hz, 200.0);
}

TEST(EurocRig, WrongMatrixShapeNamesFileAndKey) {
  MVP_SHARED_DATA_OR_SKIP(mav0, "euroc-v101-micro/mav0");
  const fs::path dir = test::scratchDir();
  writeFile(dir / "imu0" / "sensor.yaml", readFile(fs::path(mav0) / "imu0" / "sensor.yaml"));
  const std::string cam0 = readFile(fs::path(mav0) / "cam0" / "sensor.yaml");
  const std::string cam0_path = writeFile(dir / "cam0" / "sensor.yaml", cam0);
  EXPECT_EQ(loadEurocRig(dir.string()).cameras.size(), 1u);

  writeFile(cam0_path, replaced(cam0, "rows: 4", "rows: 3"));
  try {
    loadEurocRig(dir.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_TRUE(names(e.what(), cam0_path, "key T_BS"));
  }
  writeFile(cam0_path, replaced(cam0, "distortion_model: radial-tangential\n", ""));
  EXPECT_THROW(loadEurocRig(dir.string()), Error);
  fs::remove(cam0_path);
  EXPECT_THROW(loadEurocRig(dir.string()), Error);
}

}  // namespace
}  // namespace mvp
