#include "core/rig.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "core/camera/camera_factory.hpp"
#include "core/config/config.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

// Calibration files print 12-17 digits, so a rotation read from them is orthonormal to ~1e-11; a
// larger defect means the matrix is not a rotation (a typo, a scale, a transposed block).
constexpr double kRotationTolerance = 1e-6;

std::string cameraName(std::size_t index) { return "cam" + std::to_string(index); }

SE3 rigidTransform(const Eigen::Matrix4d& T, const ConfigNode& node, const std::string& key) {
  if (!T.allFinite()) node.fail(key, "matrix has a non-finite entry");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-12) {
    node.fail(key, "last row is not [0, 0, 0, 1]");
  }
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double defect = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (defect > kRotationTolerance || R.determinant() < 0.0) {
    node.fail(key, "rotation block is not a rotation (orthonormality defect " + std::to_string(defect) +
                       ", determinant " + std::to_string(R.determinant()) + ")");
  }
  return SE3::fromMatrix(T);
}

// Kalibr: a list of 4 rows of 4 numbers.
SE3 readRowListTransform(const ConfigNode& node, const std::string& key) {
  const auto rows = node.get<std::vector<std::vector<double>>>(key);
  Eigen::Matrix4d T;
  if (rows.size() != 4) node.fail(key, "expected a 4x4 matrix, got " + std::to_string(rows.size()) + " rows");
  for (int r = 0; r < 4; ++r) {
    if (rows[r].size() != 4) {
      node.fail(key, "expected a 4x4 matrix, row " + std::to_string(r) + " has " +
                         std::to_string(rows[r].size()) + " entries");
    }
    for (int c = 0; c < 4; ++c) T(r, c) = rows[r][c];
  }
  return rigidTransform(T, node, key);
}

// OpenCV/EuRoC: {rows: 4, cols: 4, data: [16 numbers, row-major]}.
SE3 readOpenCvTransform(const ConfigNode& node, const std::string& key) {
  const ConfigNode matrix = node.child(key);
  const int rows = matrix.get<int>("rows");
  const int cols = matrix.get<int>("cols");
  const auto data = matrix.get<std::vector<double>>("data");
  if (rows != 4 || cols != 4 || data.size() != 16) {
    node.fail(key, "expected a 4x4 matrix, got rows " + std::to_string(rows) + ", cols " + std::to_string(cols) +
                       " and " + std::to_string(data.size()) + " data entries");
  }
  return rigidTransform(Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(data.data()), node, key);
}

double readPositive(const ConfigNode& node, const std::string& key) {
  const double value = node.get<double>(key);
  if (!(value > 0.0) || !std::isfinite(value)) node.fail(key, "must be a positive number");
  return value;
}

cv::Size readResolution(const ConfigNode& node) {
  const auto resolution = node.get<std::vector<int>>("resolution");
  if (resolution.size() != 2 || resolution[0] <= 0 || resolution[1] <= 0) {
    node.fail("resolution", "expected [width, height] with positive entries");
  }
  return {resolution[0], resolution[1]};
}

// Camera model, intrinsics and resolution; `distortion_key` is where the file keeps the coefficients.
std::shared_ptr<const CameraModel> readCameraModel(const ConfigNode& node, const std::string& distortion_key) {
  const std::string camera_model = node.get<std::string>("camera_model");
  const std::string distortion_model = node.get<std::string>("distortion_model");
  const auto intrinsics = node.get<std::vector<double>>("intrinsics");
  const auto distortion = node.get<std::vector<double>>(distortion_key);
  const cv::Size resolution = readResolution(node);
  try {
    return makeCameraModel(camera_model, distortion_model, intrinsics, distortion, resolution.width,
                           resolution.height);
  } catch (const Error& e) {
    node.fail("", e.reason());  // the factory names the model; the file and camera block are added here
  }
}

ImuNoise readImuNoise(const ConfigNode& node, const std::string& rate_key) {
  ImuNoise noise;
  noise.accel_noise_density = readPositive(node, "accelerometer_noise_density");
  noise.accel_random_walk = readPositive(node, "accelerometer_random_walk");
  noise.gyro_noise_density = readPositive(node, "gyroscope_noise_density");
  noise.gyro_random_walk = readPositive(node, "gyroscope_random_walk");
  noise.rate_hz = readPositive(node, rate_key);
  return noise;
}

// Hilti/OpenVINS masks: 0 = valid, 255 = masked. Ours is the opposite; mid-grey splits the two.
cv::Mat loadKalibrMask(const std::string& mask_path, const cv::Size& resolution, const ConfigNode& camera) {
  const cv::Mat stored = cv::imread(mask_path, cv::IMREAD_UNCHANGED);
  if (stored.empty()) throw Error(mask_path, "", "cannot decode the mask image");
  if (stored.type() != CV_8UC1) throw Error(mask_path, "", "expected an 8-bit single-channel mask");
  if (stored.size() != resolution) {
    throw Error(mask_path, "",
                "mask is " + std::to_string(stored.cols) + "x" + std::to_string(stored.rows) + " but " +
                    camera.path() + ".resolution in " + camera.source() + " is " +
                    std::to_string(resolution.width) + "x" + std::to_string(resolution.height));
  }
  cv::Mat valid;
  cv::compare(stored, 128, valid, cv::CMP_LT);
  return valid;
}

// Kalibr files name their camera blocks cam0, cam1, ...; a gap would silently drop a camera.
std::size_t countKalibrCameras(const ConfigNode& root) {
  std::set<std::size_t> indices;
  for (const auto& entry : root.yaml()) {
    const std::string key = entry.first.Scalar();
    std::size_t index = 0;
    if (key.rfind("cam", 0) != 0) continue;
    const auto [end, ec] = std::from_chars(key.data() + 3, key.data() + key.size(), index);
    if (ec == std::errc() && end == key.data() + key.size()) indices.insert(index);
  }
  if (indices.empty()) root.fail("cam0", "required key is missing");
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (!indices.count(i)) root.fail(cameraName(i), "missing, while a higher-numbered camera block exists");
  }
  return indices.size();
}

RigCamera readKalibrCamera(const ConfigNode& root, std::size_t index, const fs::path& mask_dir) {
  const ConfigNode node = root.child(cameraName(index));
  RigCamera camera;
  camera.name = cameraName(index);
  camera.model = readCameraModel(node, "distortion_coeffs");
  camera.T_imu_cam = readRowListTransform(node, "T_cam_imu").inverse();
  camera.time_shift_s = node.get<double>("timeshift_cam_imu");
  const fs::path mask_path = mask_dir / ("mask_" + camera.name + ".png");
  std::error_code ec;
  if (fs::exists(mask_path, ec)) camera.valid_mask = loadKalibrMask(mask_path.string(), readResolution(node), node);
  return camera;
}

RigCamera readEurocCamera(const std::string& sensor_path, std::size_t index, const SE3& T_body_imu) {
  const ConfigNode node = Config::load(sensor_path).root();
  RigCamera camera;
  camera.name = cameraName(index);
  camera.model = readCameraModel(node, "distortion_coefficients");
  camera.T_imu_cam = T_body_imu.inverse() * readOpenCvTransform(node, "T_BS");
  return camera;
}

}  // namespace

const RigCamera& Rig::camera(std::size_t index) const {
  if (index >= cameras.size()) {
    throw Error("rig", "", "camera " + std::to_string(index) + " requested, the rig has " +
                               std::to_string(cameras.size()));
  }
  return cameras[index];
}

Rig loadKalibrRig(const std::string& imucam_path, const std::string& imu_path, const std::string& mask_dir) {
  const ConfigNode imucam = Config::load(imucam_path).root();
  const fs::path masks = mask_dir.empty() ? fs::path(imucam_path).parent_path() : fs::path(mask_dir);
  Rig rig;
  const std::size_t camera_count = countKalibrCameras(imucam);
  for (std::size_t i = 0; i < camera_count; ++i) rig.cameras.push_back(readKalibrCamera(imucam, i, masks));

  const ConfigNode imu = Config::load(imu_path).root().child("imu0");
  rig.imu = readImuNoise(imu, "update_rate");
  // OpenVINS' T_i_b maps body to IMU; absent means the body is the IMU.
  if (imu.has("T_i_b")) rig.T_body_imu = readRowListTransform(imu, "T_i_b").inverse();
  return rig;
}

Rig loadEurocRig(const std::string& mav0_dir) {
  const fs::path root(mav0_dir);
  const ConfigNode imu = Config::load((root / "imu0" / "sensor.yaml").string()).root();
  Rig rig;
  rig.imu = readImuNoise(imu, "rate_hz");
  rig.T_body_imu = readOpenCvTransform(imu, "T_BS");
  const auto sensorFile = [&](std::size_t i) { return root / cameraName(i) / "sensor.yaml"; };
  // cam0 is required (its missing file is the error); further cameras are the consecutive folders.
  rig.cameras.push_back(readEurocCamera(sensorFile(0).string(), 0, rig.T_body_imu));
  std::error_code ec;
  for (std::size_t i = 1; fs::exists(sensorFile(i), ec); ++i) {
    rig.cameras.push_back(readEurocCamera(sensorFile(i).string(), i, rig.T_body_imu));
  }
  return rig;
}

}  // namespace mvp
