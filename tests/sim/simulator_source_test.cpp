// The `simulator` source: a run without a dataset folder, and the same messages as replaying the dataset
// `simulate` writes for the same scenario and seed.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "core/io/tum.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"
#include "core/pipeline/run_pipeline.hpp"
#include "sim/simulation.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::sim {
namespace {

const std::string kScenarios = std::string(MVP_SOURCE_DIR) + "/configs/scenarios";

// The demo at a tiny resolution and 2 s, plus `extra` YAML.
std::string tinyDemo(const std::string& dir, const std::string& extra = "") {
  const std::string path = dir + "/tiny_demo.yaml";
  std::ofstream(path) << "base: " << kScenarios << "/demo.yaml\n"
                      << "rig: {calibration: " << kScenarios << "/demo_rig/imucam.yaml, imu: " << kScenarios
                      << "/demo_rig/imu.yaml, resolution_scale: 0.08}\nduration_s: 2.0\n" << extra;
  return path;
}

struct Collector : Emitter {
  std::vector<MessagePtr> messages;
  void emit(const std::string&, MessagePtr message) override { messages.push_back(std::move(message)); }
};

// Runs `type` as a lone source with `params` (YAML) and returns everything it emits.
std::vector<MessagePtr> drain(const std::string& type, const std::string& params, const std::string& dataset_dir,
                              const std::string& run_dir) {
  std::unique_ptr<Module> module = ModuleRegistry::instance().create(type, "module");
  auto& source = dynamic_cast<SourceModule&>(*module);
  const Config config = Config::fromString(params, run_dir + "/params.yaml");
  source.configure(config.root());
  const std::string dir = source.generateDataset(run_dir).value_or(dataset_dir);
  const Rig rig = resolveRig(dir, "", "", "");
  RunContext context;
  context.dataset_dir = dir;
  context.rig = &rig;
  source.start(context);
  Collector out;
  while (source.produce(out)) {
  }
  return out.messages;
}

TEST(SimulatorSource, RunsDeadReckoningWithoutADataset) {
  const std::string dir = test::scratchDir();
  RunOptions run;
  run.config_path = std::string(MVP_SOURCE_DIR) + "/configs/simulated_dead_reckoning.yaml";
  run.output_dir = dir + "/run";
  run.show_progress = false;
  run.overrides = {"modules.source.params.scenario=" + tinyDemo(dir), "modules.source.params.render_images=true"};
  const nlohmann::json report = runPipeline(run);
  EXPECT_EQ(report["frames"].get<std::size_t>(), 30u);  // 2 s at 15 Hz
  const std::vector<StampedPose> trajectory = readTum(dir + "/run/trajectory.tum");
  EXPECT_EQ(trajectory.size(), 30u);
  EXPECT_EQ(readTum(dir + "/run/simulated/groundtruth.tum").size(), 30u);
}

TEST(SimulatorSource, EmitsTheMessagesOfTheWrittenDatasetFaultsIncluded) {
  const std::string dir = test::scratchDir();
  SimulateOptions simulate;
  // Frames 8-13 dark, 18-23 without texture (15 Hz): both sources must render the faults alike.
  simulate.scenario = tinyDemo(dir, "faults: {dark: [{start_s: 0.5, duration_s: 0.4}], "
                                    "textureless: [{start_s: 1.2, duration_s: 0.4}]}\n");
  simulate.out_dir = dir + "/dataset";
  simulate.threads = 1;
  simulateToDataset(simulate);

  const std::vector<MessagePtr> replayed = drain("asl_source", "{}", dir + "/dataset", dir + "/replay");
  const std::vector<MessagePtr> simulated =
      drain("simulator", "scenario: " + simulate.scenario + "\nthreads: 2\n", "", dir + "/live");
  ASSERT_EQ(replayed.size(), simulated.size());
  std::size_t images = 0;
  std::size_t dark_images = 0;
  for (std::size_t i = 0; i < replayed.size(); ++i) {
    ASSERT_EQ(replayed[i]->t, simulated[i]->t) << "message " << i;
    if (const auto* a = dynamic_cast<const ImuMessage*>(replayed[i].get())) {
      const auto* b = dynamic_cast<const ImuMessage*>(simulated[i].get());
      ASSERT_NE(b, nullptr) << "message " << i;
      EXPECT_EQ(a->sample.gyro, b->sample.gyro) << "message " << i;
      EXPECT_EQ(a->sample.accel, b->sample.accel) << "message " << i;
      continue;
    }
    const auto* a = dynamic_cast<const ImageMessage*>(replayed[i].get());
    const auto* b = dynamic_cast<const ImageMessage*>(simulated[i].get());
    ASSERT_TRUE(a && b) << "message " << i;
    EXPECT_EQ(a->camera, b->camera);
    EXPECT_EQ(a->t_ns, b->t_ns);
    EXPECT_EQ(a->index, b->index);
    ASSERT_EQ(a->image.size(), b->image.size());
    EXPECT_EQ(cv::norm(a->image, b->image, cv::NORM_INF), 0.0) << "camera " << a->camera << " frame " << a->index;
    dark_images += cv::mean(b->image)[0] < 10.0 ? 1 : 0;
    ++images;
  }
  EXPECT_EQ(images, 60u);
  EXPECT_EQ(dark_images, 12u);  // 6 frames x 2 cameras
}

TEST(SimulatorSource, UnknownParameterIsRejectedWithItsKeyPath) {
  const std::string dir = test::scratchDir();
  RunOptions run;
  run.config_path = std::string(MVP_SOURCE_DIR) + "/configs/simulated_dead_reckoning.yaml";
  run.output_dir = dir + "/run";
  run.show_progress = false;
  run.overrides = {"modules.source.params.scenario=" + tinyDemo(dir), "modules.source.params.resolution=2"};
  try {
    runPipeline(run);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvp::sim
