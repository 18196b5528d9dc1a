#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

const std::string kScenarioDir = std::string(MVP_SOURCE_DIR) + "/configs/scenarios";

std::string writeScenario(const std::string& text) {
  const std::string dir = test::scratchDir();
  // A rig beside the scenario: the repository's demo rig, referenced by absolute path.
  std::ofstream(dir + "/plan.png") << "not really a png";
  const std::string path = dir + "/scenario.yaml";
  std::ofstream(path) << text;
  return path;
}

const std::string kRig = "rig: {calibration: " + kScenarioDir + "/demo_rig/imucam.yaml, imu: " + kScenarioDir +
                         "/demo_rig/imu.yaml}\n";

std::string errorOf(const std::string& path) {
  try {
    loadScenario(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, RequiredKeysOnlyGiveTheRealisticDefaults) {
  const Scenario s = loadScenario(writeScenario("floorplan: plan.png\ntrajectory: {tour: {}}\n" + kRig));
  EXPECT_EQ(s.floorplan.path, (fs::path(s.source).parent_path() / "plan.png").lexically_normal().string());
  EXPECT_DOUBLE_EQ(s.rig.resolution_scale, 0.5);
  EXPECT_DOUBLE_EQ(s.init_pose_time_offset_s, 5.0);
  EXPECT_DOUBLE_EQ(s.init_pose_error.xy_sigma_m, 0.0);
  // Site-like, not easy: walls missing and offset, clutter, noise, label noise.
  EXPECT_GT(s.as_built.missing_interior_fraction, 0.0);
  EXPECT_GT(s.as_built.clutter_per_100m2, 0.0);
  EXPECT_GT(s.appearance.noise_sigma, 0.0);
  EXPECT_GT(s.appearance.label_noise.confusion_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.imu.noise_scale, 1.0);
  EXPECT_NE(s.rig.imu.find("demo_rig/imu.yaml"), std::string::npos);
}

TEST(Scenario, UnknownKeyNamesFileAndKey) {
  const std::string path = writeScenario("floorplan: plan.png\ntrajectory: {tour: {sped_mps: 1}}\n" + kRig);
  const std::string message = errorOf(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("trajectory.tour.sped_mps"), std::string::npos) << message;
}

TEST(Scenario, MissingPlanNamesTheKeyAndTheFile) {
  const std::string path = writeScenario("floorplan: nowhere.png\ntrajectory: {tour: {}}\n" + kRig);
  const std::string message = errorOf(path);
  EXPECT_NE(message.find("floorplan"), std::string::npos) << message;
  EXPECT_NE(message.find("nowhere.png"), std::string::npos) << message;
  EXPECT_NE(errorOf(writeScenario("trajectory: {tour: {}}\n" + kRig)).find("floorplan"), std::string::npos);
}

TEST(Scenario, TrajectoryMustBeExactlyOneOfReplayAndTour) {
  const std::string message = errorOf(writeScenario("floorplan: plan.png\ntrajectory: {}\n" + kRig));
  EXPECT_NE(message.find("exactly one"), std::string::npos) << message;
}

TEST(Scenario, OutOfRangeValueIsAnError) {
  const std::string message =
      errorOf(writeScenario("floorplan: plan.png\ntrajectory: {tour: {}}\n" + kRig + "appearance: {vignetting: 3}\n"));
  EXPECT_NE(message.find("appearance.vignetting"), std::string::npos) << message;
}

TEST(Scenario, DarkIntervalsDarkenTheirFramesOnly) {
  const Scenario s = loadScenario(writeScenario("floorplan: plan.png\ntrajectory: {tour: {}}\n" + kRig +
                                                "faults: {dark: [{start_s: 8, duration_s: 2}, {start_s: 20, duration_s: 1, "
                                                "brightness: 0}]}\n"));
  ASSERT_EQ(s.faults.dark.size(), 2u);
  double brightness = 1.0;
  EXPECT_FALSE(s.faults.isDark(7.99, &brightness));
  EXPECT_TRUE(s.faults.isDark(8.0, &brightness));
  EXPECT_DOUBLE_EQ(brightness, 0.02);
  EXPECT_FALSE(s.faults.isDark(10.0, &brightness));
  EXPECT_TRUE(s.faults.isDark(20.5, &brightness));
  EXPECT_DOUBLE_EQ(brightness, 0.0);
  const std::string message = errorOf(writeScenario("floorplan: plan.png\ntrajectory: {tour: {}}\n" + kRig +
                                                    "faults: {dark: [{start_s: 8}]}\n"));
  EXPECT_NE(message.find("faults.dark"), std::string::npos) << message;
  EXPECT_NE(message.find("duration_s"), std::string::npos) << message;
}

TEST(Scenario, TexturelessIntervalsAreReadAndFound) {
  const Scenario s = loadScenario(writeScenario("floorplan: plan.png\ntrajectory: {tour: {}}\n" + kRig +
                                                "faults: {textureless: [{start_s: 8, duration_s: 2, contrast: 0.1}]}\n"));
  ASSERT_EQ(s.faults.textureless.size(), 1u);
  EXPECT_EQ(s.faults.texturelessAt(7.99), nullptr);
  ASSERT_NE(s.faults.texturelessAt(8.0), nullptr);
  EXPECT_DOUBLE_EQ(s.faults.texturelessAt(9.9)->contrast, 0.1);
  EXPECT_EQ(s.faults.texturelessAt(10.0), nullptr);
  const std::string message = errorOf(writeScenario("floorplan: plan.png\ntrajectory: {tour: {}}\n" + kRig +
                                                    "faults: {textureless: [{start_s: 8, duration_s: 1, contrast: 2}]}\n"));
  EXPECT_NE(message.find("faults.textureless"), std::string::npos) << message;
  EXPECT_NE(message.find("contrast"), std::string::npos) << message;
}

TEST(Scenario, BuiltinNamesResolveAndUnknownNamesFail) {
  EXPECT_EQ(resolveScenarioPath("demo", kScenarioDir), kScenarioDir + "/demo.yaml");
  EXPECT_THROW(resolveScenarioPath("no_such_scenario", kScenarioDir), Error);
}

TEST(Scenario, EveryBuiltinScenarioLoadsOrNamesTheMissingSharedData) {
  for (const auto& entry : fs::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() != ".yaml") continue;
    try {
      const Scenario s = loadScenario(entry.path().string());
      EXPECT_FALSE(s.name.empty());
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("shared"), std::string::npos) << entry.path() << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace mvp::sim
