#include "sim/simulation.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/io/asl_dataset.hpp"
#include "core/io/json_file.hpp"
#include "core/io/tum.hpp"
#include "core/rig.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

const std::string kScenarios = std::string(MVP_SOURCE_DIR) + "/configs/scenarios";

// The demo scenario at a tiny resolution and 6 s, so the whole dataset is written in about a second.
std::string tinyDemo(const std::string& dir, const std::string& extra = "") {
  const std::string path = dir + "/tiny_demo.yaml";
  std::ofstream(path) << "base: " << kScenarios << "/demo.yaml\n"
                      << "rig: {calibration: " << kScenarios << "/demo_rig/imucam.yaml, imu: " << kScenarios
                      << "/demo_rig/imu.yaml, resolution_scale: 0.08}\nduration_s: 6.0\n" << extra;
  return path;
}

// The tiny demo's options, written into dir/dataset on two rendering threads.
SimulateOptions tinyDemoInto(const std::string& dir) {
  SimulateOptions options;
  options.scenario = tinyDemo(dir);
  options.out_dir = dir + "/dataset";
  options.threads = 2;
  return options;
}

TEST(Simulation, DemoWritesADatasetTheReaderOpensWithoutSharedData) {
  const std::string dir = test::scratchDir();
  const SimulateOptions options = tinyDemoInto(dir);
  const SimulateSummary summary = simulateToDataset(options);
  EXPECT_NEAR(summary.duration_s, 6.0, 0.1);  // the demo renders at 15 Hz

  const AslDataset dataset = AslDataset::open(options.out_dir);
  ASSERT_EQ(dataset.cameraCount(), 2u);
  EXPECT_EQ(dataset.images(0).size(), summary.frames);
  EXPECT_EQ(dataset.images(1).size(), summary.frames);
  const double imu_span = dataset.imu().back().t - dataset.imu().front().t;
  EXPECT_NEAR(static_cast<double>(dataset.imu().size() - 1) / imu_span, 1000.0, 0.5);
  // IMU data covers every frame on the IMU clock.
  const Rig rig = loadKalibrRig(dataset.calibDir() + "/kalibr_imucam_chain.yaml", dataset.calibDir() + "/kalibr_imu_chain.yaml");
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.camera(0).model->width(), 118);
  EXPECT_FALSE(rig.camera(0).valid_mask.empty());
  const double first_frame = static_cast<double>(dataset.images(0).front().t_ns) * 1e-9;
  EXPECT_LT(dataset.imu().front().t, first_frame + rig.camera(0).time_shift_s);
  const cv::Mat image = dataset.loadImage(1, summary.frames / 2);
  EXPECT_EQ(image.cols, 118);
  EXPECT_GT(cv::mean(image, rig.camera(1).valid_mask)[0], 20.0);

  for (const char* file : {"floorplan.png", "floorplan.dxf", "floorplan.yaml", "groundtruth.tum", "init_pose.tum",
                           "walls_gt.json", "scenario.json"}) {
    EXPECT_FALSE(dataset.path(file).empty()) << file;
  }
  EXPECT_TRUE(fs::exists(dataset.root() + "/cam0/labels/" + fs::path(dataset.images(0).front().path).filename().string()));
  const std::vector<StampedPose> gt = readTum(dataset.path("groundtruth.tum"));
  EXPECT_EQ(gt.size(), summary.frames);
  const std::vector<StampedPose> init = readTum(dataset.path("init_pose.tum"));
  ASSERT_EQ(init.size(), 1u);
  EXPECT_NEAR(init[0].t - gt.front().t, 5.0, 0.07);  // the Hilti convention, on a frame
  const nlohmann::json walls = readJsonFile(dataset.path("walls_gt.json"));
  ASSERT_GT(walls["walls"].size(), 10u);
  int visible = 0;
  for (const auto& wall : walls["walls"]) visible += wall["visible"].get<bool>();
  EXPECT_GT(visible, 0);
  EXPECT_TRUE(walls["walls"][0].contains("plan_face"));
}

// The textureless fault: the frames of its interval lose the surfaces' texture (less image detail than
// the same frames textured), the frames outside it are exactly those of the sequence without the fault.
TEST(Simulation, ATexturelessIntervalPlainsItsFramesOnly) {
  const std::string dir = test::scratchDir();
  SimulateOptions options;
  options.threads = 2;
  options.scenario = tinyDemo(dir);
  options.out_dir = dir + "/textured";
  simulateToDataset(options);
  std::ofstream(dir + "/plain.yaml") << "base: tiny_demo.yaml\nfaults: {textureless: [{start_s: 2.0, duration_s: 2.0}]}\n";
  options.scenario = dir + "/plain.yaml";
  options.out_dir = dir + "/plain";
  simulateToDataset(options);
  const AslDataset textured = AslDataset::open(dir + "/textured");
  const AslDataset plain = AslDataset::open(dir + "/plain");
  ASSERT_EQ(textured.images(0).size(), plain.images(0).size());
  const auto detail = [](const cv::Mat& image) {
    cv::Mat laplacian;
    cv::Laplacian(image, laplacian, CV_64F);
    cv::Scalar mean, sigma;
    cv::meanStdDev(laplacian, mean, sigma);
    return sigma[0];
  };
  const double t0 = static_cast<double>(textured.images(0).front().t_ns) * 1e-9;
  int inside = 0;
  for (std::size_t f = 0; f < plain.images(0).size(); ++f) {
    const double since = static_cast<double>(plain.images(0)[f].t_ns) * 1e-9 - t0;
    for (const std::size_t camera : {0u, 1u}) {
      const cv::Mat a = textured.loadImage(camera, f), b = plain.loadImage(camera, f);
      if (since >= 2.0 && since < 4.0) {
        EXPECT_LT(detail(b), detail(a)) << "frame " << f << " camera " << camera;
        inside += camera == 0;
      } else {
        EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << "frame " << f << " camera " << camera;
      }
    }
  }
  EXPECT_EQ(inside, 30);  // 2 s at 15 Hz
}

TEST(Simulation, SameSeedSameDataAndSeedOverrideChangesIt) {
  const std::string dir = test::scratchDir();
  SimulateOptions options;
  options.scenario = tinyDemo(dir);
  options.render = false;
  options.out_dir = dir + "/a";
  simulateToDataset(options);
  options.out_dir = dir + "/b";
  simulateToDataset(options);
  options.out_dir = dir + "/c";
  options.seed = 99;
  simulateToDataset(options);
  const auto imu = [&](const std::string& d) {
    std::ifstream in(dir + "/" + d + "/imu0/data.csv");
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(imu("a"), imu("b"));
  EXPECT_NE(imu("a"), imu("c"));
}

TEST(Simulation, TheSiteDigestIsStableAndFollowsWhatTheSimulatorMakes) {
  const std::string dir = test::scratchDir();
  SimulateOptions options;
  options.scenario = tinyDemo(dir);
  const std::string digest = simulatedSiteDigest(options);
  EXPECT_EQ(digest.size(), 8u);
  EXPECT_EQ(simulatedSiteDigest(options), digest);
  options.duration_s = 5.0;  // another motion
  EXPECT_NE(simulatedSiteDigest(options), digest);
  options.duration_s.reset();
  options.seed = 99;  // another site and IMU noise
  EXPECT_NE(simulatedSiteDigest(options), digest);
}

TEST(Simulation, TheSiteDigestSeesThePixelsAndIsWhatTheRenderCarries) {
  const std::string dir = test::scratchDir();
  const SimulateOptions options = tinyDemoInto(dir);
  const SimulateSummary summary = simulateToDataset(options);
  EXPECT_EQ(summary.digest, simulatedSiteDigest(options));
  EXPECT_EQ(readJsonFile(options.out_dir + "/scenario.json")["digest"].get<std::string>(), summary.digest);

  // The same motion, IMU and site seen through other image noise: only the pixels tell the two apart.
  SimulateOptions noisier = options;
  fs::create_directories(dir + "/noisier");
  noisier.scenario = tinyDemo(dir + "/noisier", "appearance: {noise_sigma: 5.0}\n");
  EXPECT_NE(simulatedSiteDigest(noisier), summary.digest);

  SimulateOptions no_images = options;  // no images, no digest: such a folder never passes for a render
  no_images.render = false;
  no_images.out_dir = dir + "/no_images";
  EXPECT_TRUE(simulateToDataset(no_images).digest.empty());
}

TEST(Simulation, MeasurementsAreWrittenAsLandmarksAndObservations) {
  const std::string dir = test::scratchDir();
  SimulateOptions options;
  options.scenario = tinyDemo(dir);
  options.render = false;
  options.measurements = true;
  options.out_dir = dir + "/m";
  simulateToDataset(options);
  std::ifstream landmarks(options.out_dir + "/landmarks.csv");
  std::ifstream observations(options.out_dir + "/observations.csv");
  std::string line;
  std::getline(landmarks, line);
  EXPECT_EQ(line, "id,x,y,z,surface");
  std::size_t landmark_count = 0;
  while (std::getline(landmarks, line)) ++landmark_count;
  std::getline(observations, line);
  EXPECT_EQ(line, "#timestamp [ns],camera,landmark,u,v");
  std::size_t observation_count = 0;
  while (std::getline(observations, line)) {
    std::stringstream fields(line);
    std::string t_ns, camera, landmark;
    std::getline(fields, t_ns, ',');
    std::getline(fields, camera, ',');
    std::getline(fields, landmark, ',');
    EXPECT_LT(std::stoul(landmark), landmark_count);
    EXPECT_LT(std::stoul(camera), 2u);
    ++observation_count;
  }
  EXPECT_GT(landmark_count, 500u);
  EXPECT_GT(observation_count, 1000u);
}

TEST(Simulation, ATrajectoryLeavingThePlanIsAClearError) {
  const std::string dir = test::scratchDir();
  // A replay far outside the generated site's extent.
  {
    std::ofstream tum(dir + "/away.tum");
    for (int i = 0; i < 50; ++i) tum << 100.0 + 0.1 * i << " " << 500.0 + 0.1 * i << " 3 1.2 0 0 0 1\n";
  }
  const std::string path = dir + "/away.yaml";
  std::ofstream(path) << "floorplan: {generate: {seed: 1}}\ntrajectory: {tum: away.tum}\n"
                      << "rig: {calibration: " << kScenarios << "/demo_rig/imucam.yaml, imu: " << kScenarios
                      << "/demo_rig/imu.yaml}\n";
  SimulateOptions options;
  options.scenario = path;
  options.out_dir = dir + "/out";
  options.render = false;
  try {
    simulateToDataset(options);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("leaves the plan"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Simulation, ReplayGroundTruthFollowsTheRealReference) {
  MVP_SHARED_DATA_OR_SKIP(tum, "hilti2026/groundtruth/floor_1_2025-05-05_run_1.txt");
  const std::string dir = test::scratchDir();
  SimulateOptions options;
  options.scenario = kScenarios + "/floor_1-2025-05-05.yaml";
  options.out_dir = dir;
  options.render = false;
  options.duration_s = 40.0;
  simulateToDataset(options);
  const std::vector<StampedPose> gt = readTum(dir + "/groundtruth.tum");
  const std::vector<StampedPose> reference = readTum(tum);
  double sum = 0;
  std::size_t j = 0;
  for (const StampedPose& p : gt) {
    while (j < reference.size() && reference[j].t < p.t - 1e-6) ++j;
    ASSERT_LT(j, reference.size());
    ASSERT_NEAR(reference[j].t, p.t, 1e-6);  // replays render at the reference's stamps
    sum += (reference[j].pose.translation() - p.pose.translation()).squaredNorm();
  }
  EXPECT_LT(std::sqrt(sum / gt.size()), 0.02);
  EXPECT_NEAR(gt.back().t - gt.front().t, 40.0, 0.07);  // frames every 33.4 ms
  // Doors were cut where the reference crosses planned walls.
  const nlohmann::json report = readJsonFile(dir + "/scenario.json");
  EXPECT_GE(report["doors_cut"].get<int>(), 1);
}

}  // namespace
}  // namespace mvp::sim
