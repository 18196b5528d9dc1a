// The `ros2_bag` source runs a pipeline straight from a bag, with the rig named in the configuration.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/io/tum.hpp"
#include "core/pipeline/run_pipeline.hpp"
#include "tests/support/hilti_bag.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/support/synthetic_dataset.hpp"

namespace mvp {
namespace {

TEST(Ros2BagSource, RunsDeadReckoningFromABag) {
  const std::string dir = test::scratchDir();
  const std::string bag = test::writeHiltiBag(dir, "bag", {.frames = 20});
  test::SyntheticDatasetOptions calib_only;
  calib_only.duration_s = 0.1;
  test::writeSyntheticDataset(dir + "/rig", calib_only);  // only its calib/ is used

  RunOptions run;
  run.config_path = std::string(MVP_SOURCE_DIR) + "/configs/dead_reckoning.yaml";
  run.dataset_dir = bag;
  run.output_dir = dir + "/run";
  run.show_progress = false;
  run.overrides = {"modules.source.type=ros2_bag", "modules.source.params.decode_images=true",
                   "rig.calibration=" + dir + "/rig/calib/kalibr_imucam_chain.yaml"};
  const nlohmann::json report = runPipeline(run);
  EXPECT_EQ(report["frames"].get<std::size_t>(), 20u);
  EXPECT_EQ(report["modules"]["source"]["type"], "ros2_bag");
  const std::vector<StampedPose> trajectory = readTum(dir + "/run/trajectory.tum");
  EXPECT_EQ(trajectory.size(), 20u);
  EXPECT_NEAR(trajectory.front().t, 10000.0, 1e-9);
}

TEST(Ros2BagSource, WithoutARigTheRunSaysWhatIsMissing) {
  const std::string dir = test::scratchDir();
  RunOptions run;
  run.config_path = std::string(MVP_SOURCE_DIR) + "/configs/dead_reckoning.yaml";
  run.dataset_dir = test::writeHiltiBag(dir, "bag", {.frames = 2});
  run.output_dir = dir + "/run";
  run.show_progress = false;
  run.overrides = {"modules.source.type=ros2_bag"};
  try {
    runPipeline(run);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("names no rig.calibration"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvp
