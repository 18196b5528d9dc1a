// End to end: the visual-inertial SLAM (configs/vio.yaml) on a short sequence of the demo site, rendered
// once per test program, and on degraded copies of it (black frames, a camera missing, an IMU gap), plus
// a start standing still for 10 s and a tour back to its start (loop closing); the SLAM with the wall
// module (configs/walls.yaml) on it, and the full pipeline with the floor-plan integration (configs/full.yaml) against it without the plan.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/io/tum.hpp"
#include "core/pipeline/run_pipeline.hpp"
#include "eval/run_evaluation.hpp"
#include "sim/simulation.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

namespace fs = std::filesystem;
const std::string kConfigs = std::string(MVP_SOURCE_DIR) + "/configs";

// The demo site and rig, `standing_s` at rest then walking, `duration_s` in all.
std::string renderSequence(const std::string& dir, double standing_s, double duration_s) {
  const std::string scenario = dir + "/scenario.yaml";
  std::ofstream(scenario) << "base: " << kConfigs << "/scenarios/demo.yaml\n"
                          << "trajectory: {tour: {waypoints: 6, standing_s: " << standing_s
                          << ", turn_in_place_every_s: 40.0}}\n"
                          << "rig: {calibration: " << kConfigs << "/scenarios/demo_rig/imucam.yaml, imu: " << kConfigs
                          << "/scenarios/demo_rig/imu.yaml, resolution_scale: 0.35}\n";
  sim::SimulateOptions options;
  options.scenario = scenario;
  options.out_dir = dir + "/dataset";
  options.duration_s = duration_s;
  options.threads = 2;
  sim::simulateToDataset(options);
  return options.out_dir;
}

// 15 s: 2 s at rest, then walking.
const std::string& shortSequence() {
  static const std::string dataset = renderSequence(test::scratchDir(), 2.0, 15.0);
  return dataset;
}

nlohmann::json runVio(const std::string& dataset, const std::string& out, std::vector<std::string> overrides = {},
                      const std::string& config = "vio.yaml") {
  RunOptions run;
  run.config_path = kConfigs + "/" + config;
  run.dataset_dir = dataset;
  run.output_dir = out;
  run.show_progress = false;
  run.overrides = std::move(overrides);
  run.overrides.push_back("pipeline.threads=0");  // deterministic: the assertions hold bit for bit
  return runPipeline(run);
}

eval::TrajectoryEvaluation evaluate(const std::string& dataset, const std::string& run) {
  eval::EvaluationRequest request;
  request.dataset_dir = dataset;
  request.run_dir = run;
  return eval::evaluateRun(request).trajectory;
}

std::string slurp(const std::string& path) {
  std::ostringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

// A copy of the dataset to damage.
std::string copyDataset(const std::string& from, const std::string& to) {
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  return to;
}

// Keeps the data rows of a csv whose first field (ns) is outside [t0, t1) seconds after the first row.
void dropRows(const std::string& csv, double t0, double t1) {
  std::istringstream in(slurp(csv));
  std::ostringstream out;
  std::string line;
  double first = -1.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out << line << '\n';
      continue;
    }
    const double t = std::stod(line.substr(0, line.find(','))) * 1e-9;
    if (first < 0) first = t;
    if (t - first >= t0 && t - first < t1) continue;
    out << line << '\n';
  }
  std::ofstream(csv) << out.str();
}

// Frames [first, last) of both cameras made black.
void blackenFrames(const std::string& dataset, std::size_t first, std::size_t last) {
  for (const char* camera : {"cam0", "cam1"}) {
    std::vector<fs::path> images;
    for (const auto& entry : fs::directory_iterator(dataset + "/" + camera + "/data")) images.push_back(entry.path());
    std::sort(images.begin(), images.end());
    for (std::size_t i = first; i < last && i < images.size(); ++i) {
      const cv::Mat image = cv::imread(images[i].string(), cv::IMREAD_UNCHANGED);
      cv::imwrite(images[i].string(), cv::Mat::zeros(image.size(), image.type()));
    }
  }
}

TEST(VisualInertialSlam, InitializesAndTracksEveryFrameOfAShortSequence) {
  const std::string run = test::scratchDir() + "/run";
  const nlohmann::json report = runVio(shortSequence(), run);
  const nlohmann::json& slam = report["modules"]["slam"];
  EXPECT_TRUE(slam["inertial_initialized"].get<bool>());
  EXPECT_EQ(slam["frames_without_pose"].get<std::size_t>(), 0u);
  EXPECT_EQ(slam["map_resets"].get<std::size_t>(), 0u);
  EXPECT_GT(report["keyframes"].get<std::size_t>(), 10u);
  // vio.yaml seeds the map across the cameras from the first frames, at rest (once the IMU has shown
  // 0.3 s of it): the IMU initialization follows after its 2 s, with the seed's scale, and the IMU
  // measures the scale itself once walking (here at that initialization already: the walk begins at 2 s).
  EXPECT_EQ(report["initializer"], "cross_camera_seed");
  EXPECT_GE(report["time_to_metric_scale_s"].get<double>(), 2.0);
  EXPECT_LE(report["time_to_metric_scale_s"].get<double>(), 3.0);
  EXPECT_GE(slam["seed_matches"].get<std::size_t>(), 10u);
  EXPECT_GT(slam["seed_points_dropped"].get<std::size_t>(), 0u);
  EXPECT_GE(slam["time_to_imu_observed_scale_s"].get<double>(), report["time_to_metric_scale_s"].get<double>());
  EXPECT_LT(slam["time_to_imu_observed_scale_s"].get<double>(), 8.0);
  const eval::TrajectoryEvaluation e = evaluate(shortSequence(), run);
  EXPECT_GE(e.coverage, 0.99);
  EXPECT_LT(e.ape_3d.rmse, 0.25);
  EXPECT_LT(e.ape_3d.max, 0.6);
  // Anchored to init_pose.tum, so the plan-frame error is bounded too.
  EXPECT_LT(e.ape_2d.rmse, 0.5);
  EXPECT_GT(fs::file_size(run + "/map.ply"), 1000u);
}

// Two runs of the program, as a user repeats an experiment. (Within one process the heap's history
// differs between runs, and with it the addresses that order Ceres' elimination groups: the last bits of
// a solution then differ.) Between program runs the last bits can differ too: a fresh-clone CI run
// gave two trajectories 6e-14 m apart (the rest-start IMU initialization on the seeded map is ill
// conditioned enough to show it), so the runs must agree to far below any error we measure, not bit
// for bit.
TEST(VisualInertialSlam, TheDeterministicModeRepeatsItsTrajectory) {
  const std::string dir = test::scratchDir();
  for (const char* run : {"/a", "/b"}) {
    const test::CliResult result = test::runCli("run --config " + kConfigs + "/vio.yaml --dataset " + shortSequence() +
                                                " --out " + dir + run + " --set pipeline.threads=0 --no-progress");
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  const std::vector<StampedPose> a = readTum(dir + "/a/trajectory.tum");
  const std::vector<StampedPose> b = readTum(dir + "/b/trajectory.tum");
  ASSERT_GT(a.size(), 100u);
  ASSERT_EQ(a.size(), b.size());
  double worst_m = 0.0, worst_rad = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].t, b[i].t) << "pose " << i;
    const SE3 delta = a[i].pose.inverse() * b[i].pose;
    worst_m = std::max(worst_m, delta.translation().norm());
    worst_rad = std::max(worst_rad, Eigen::AngleAxisd(delta.rotation()).angle());
  }
  EXPECT_LT(worst_m, 1e-9) << "the two runs differ";
  EXPECT_LT(worst_rad, 1e-9) << "the two runs differ";
}

TEST(VisualInertialSlam, TheThreadedModeTracksTheSameSequence) {
  const std::string run = test::scratchDir() + "/run";
  RunOptions options;
  options.config_path = kConfigs + "/vio.yaml";  // as shipped: one thread per module
  options.dataset_dir = shortSequence();
  options.output_dir = run;
  options.show_progress = false;
  const nlohmann::json report = runPipeline(options);
  EXPECT_GT(report["threads"].get<int>(), 0);
  // Local mapping ran in its own thread and mapped keyframes.
  const nlohmann::json& slam = report["modules"]["slam"];
  EXPECT_TRUE(slam["local_mapping_thread"].get<bool>());
  EXPECT_GT(slam["points_created"].get<int>(), 1000);
  EXPECT_GT(slam["points_fused"].get<int>(), 0);
  EXPECT_TRUE(slam["inertial_initialized"].get<bool>());
  const eval::TrajectoryEvaluation e = evaluate(shortSequence(), run);
  EXPECT_GE(e.coverage, 0.99);
  EXPECT_LT(e.ape_3d.rmse, 0.25);
}

TEST(VisualInertialSlam, RunsOnOneCamera) {
  const std::string run = test::scratchDir() + "/run";
  const nlohmann::json report = runVio(shortSequence(), run, {"modules.slam.params.slam.cameras=[0]"});
  EXPECT_EQ(report["modules"]["slam"]["frames_without_pose"].get<std::size_t>(), 0u);
  EXPECT_GE(evaluate(shortSequence(), run).coverage, 0.99);
}

TEST(VisualInertialSlam, SurvivesBlackFramesAMissingCameraAndAnImuGap) {
  const std::string dir = test::scratchDir();
  const std::string dataset = copyDataset(shortSequence(), dir + "/damaged");
  // 1 s of black frames in both cameras from t = 8 s (15 frames), cam1 missing from 10 to 12 s, no IMU
  // for 0.3 s at 6 s.
  blackenFrames(dataset, 120, 135);
  dropRows(dataset + "/cam1/data.csv", 10.0, 12.0);
  dropRows(dataset + "/imu0/data.csv", 6.0, 6.3);
  const std::string run = dir + "/run";
  const nlohmann::json report = runVio(dataset, run);
  EXPECT_GE(evaluate(dataset, run).coverage, 0.9) << report.dump(1);
}

// Lost for good: 2 s of black frames from t = 8 s, with the map given up after 1.5 s lost (3 s as shipped:
// the 15 s sequence leaves no time for that), so a second map starts after the dark. Once it is
// inertial it is merged into the first through the IMU's dead reckoning across the loss: every frame
// keeps its pose in the first map's (anchored) frame. Without merging the first map's frames lose theirs.
TEST(VisualInertialSlam, MergesTheMapStartedAfterALossIntoTheFirstThroughTheImu) {
  const std::string dir = test::scratchDir();
  const std::string dataset = copyDataset(shortSequence(), dir + "/dark");
  blackenFrames(dataset, 120, 150);
  const std::string merged = dir + "/merged", separate = dir + "/separate";
  const nlohmann::json report = runVio(dataset, merged, {"modules.slam.params.slam.max_lost_s=1.5"});
  const nlohmann::json& slam = report["modules"]["slam"];
  EXPECT_EQ(slam["map_resets"].get<std::size_t>(), 1u) << slam.dump(1);
  EXPECT_EQ(slam["maps_merged"].get<std::size_t>(), 1u) << slam.dump(1);
  ASSERT_EQ(slam["merge_dead_reckoning_s"].size(), 1u);
  EXPECT_LT(slam["merge_dead_reckoning_s"][0].get<double>(), 4.0);
  const eval::TrajectoryEvaluation e = evaluate(dataset, merged);
  EXPECT_GE(e.coverage, 0.99);
  EXPECT_LT(e.ape_3d.rmse, 0.2) << slam.dump(1);  // 0.056 m when written
  EXPECT_LT(e.ape_2d.rmse, 0.3) << slam.dump(1);  // 0.090 m
  // The frames of the loss that no map tracked are dead-reckoned from the first map's last keyframe,
  // not left at the second map's first position.
  EXPECT_LT(e.ape_2d.max, 0.5) << slam.dump(1);  // 0.170 m

  EXPECT_EQ(slam["frames_without_pose"].get<std::size_t>(), 0u);

  const nlohmann::json apart =
      runVio(dataset, separate, {"modules.slam.params.slam.max_lost_s=1.5", "modules.slam.params.slam.merge_maps=false"});
  EXPECT_LE(slam["frames_dead_reckoned_at_output"].get<std::size_t>(), 3u);
  // Apart, the first map's ~140 frames have no pose of their own: those up to 5 s before the second map
  // are dead-reckoned from it, the others have none (75 and 68 of them when written).
  const nlohmann::json& apart_slam = apart["modules"]["slam"];
  EXPECT_GT(apart_slam["frames_without_pose"].get<std::size_t>(), 50u) << apart_slam.dump(1);
  EXPECT_GT(apart_slam["frames_dead_reckoned_at_output"].get<std::size_t>(), 50u) << apart_slam.dump(1);
}

TEST(VisualInertialSlam, WaitsThroughTenSecondsAtRestBeforeWalking) {
  const std::string dir = test::scratchDir();
  const std::string dataset = renderSequence(dir, 10.0, 16.0);
  const std::string run = dir + "/run";
  const nlohmann::json report = runVio(dataset, run);
  EXPECT_EQ(report["modules"]["slam"]["frames_without_pose"].get<std::size_t>(), 0u);
  const eval::TrajectoryEvaluation e = evaluate(dataset, run);
  EXPECT_GE(e.coverage, 0.99);
  EXPECT_LT(e.ape_2d.rmse, 0.5);
}

// Walking from the first frame (the run starts 2 s into a walk): the seeding stands aside (its guessed
// depths would carry the walk at a wrong scale), the gyro-aided two-view has parallax within frames, and
// with keyframes every 0.25 s until then the IMU initialization comes after its 2 s.
TEST(VisualInertialSlam, AWalkingStartIsNotSeededAndReachesMetricScaleWithinThreeSeconds) {
  const std::string dir = test::scratchDir();
  const std::string dataset = renderSequence(dir, 0.0, 10.0);
  const std::string run = dir + "/run";
  const nlohmann::json report = runVio(dataset, run, {"modules.source.params.start_offset_s=2"});
  const nlohmann::json& slam = report["modules"]["slam"];
  EXPECT_EQ(report["initializer"], "gyro_two_view") << slam.dump(1);
  EXPECT_EQ(slam["seeded_maps"].get<std::size_t>(), 0u);
  EXPECT_GT(slam["seeding_skipped_moving"].get<std::size_t>(), 0u);
  EXPECT_LE(report["time_to_metric_scale_s"].get<double>(), 3.0);
  EXPECT_EQ(slam["frames_without_pose"].get<std::size_t>(), 0u);
  const eval::TrajectoryEvaluation e = evaluate(dataset, run);
  EXPECT_GE(e.coverage, 0.99);
  EXPECT_LT(e.ape_3d.rmse, 0.25);
}

// The demo site walked round and back to its start (configs/scenarios/demo_loop.yaml, back at 38 s of
// 45), rendered once per test program.
const std::string& loopTour() {
  static const std::string dataset = [] {
    sim::SimulateOptions options;
    options.scenario = kConfigs + "/scenarios/demo_loop.yaml";
    options.out_dir = test::scratchDir() + "/dataset";
    options.threads = 2;
    sim::simulateToDataset(options);
    return options.out_dir;
  }();
  return dataset;
}

// A copy of the loop tour in `dir` with its frames of 14-18 s black (demo_loop_dark.yaml's fault): the
// track is lost for good and a second map starts.
std::string loopTourWithTheLightsOut(const std::string& dir) {
  const std::string dataset = copyDataset(loopTour(), dir + "/dark");
  blackenFrames(dataset, 210, 270);
  return dataset;
}

// The tour with 4 s of black frames from 14 s: the track is lost, a second map starts and is merged into
// the first by dead reckoning over the dark, its seam centimetres off (0.04-0.23 m over three seeds,
// benchmarks/results/merging.md). At the return to the start the revisit is recognized, verified on
// both cameras and closed, and takes the seam's error out of the map. On the tour without the dark the
// drift is millimetres and tracking finds the start's points again by itself, so whether a loop is left
// to close there depends on the last details of the estimate, not on loop closing.
TEST(LoopClosing, ClosesTheLoopThatTakesAMergeSeamsErrorOut) {
  const std::string dir = test::scratchDir();
  const std::string dataset = loopTourWithTheLightsOut(dir);
  const nlohmann::json closed = runVio(dataset, dir + "/closed");
  const nlohmann::json& slam = closed["modules"]["slam"];
  EXPECT_EQ(slam["maps_merged"].get<std::size_t>(), 1u) << "merged through the IMU over the dark";
  const nlohmann::json& loops = slam["loop_closing"];
  ASSERT_TRUE(loops["enabled"].get<bool>()) << "configs/vio.yaml closes loops";
  EXPECT_GE(loops["loops_closed"].get<std::size_t>(), 1u) << loops.dump(1);
  const nlohmann::json open = runVio(dataset, dir + "/open", {"modules.slam.params.slam.loop_closing.enabled=false"});
  EXPECT_FALSE(open["modules"]["slam"]["loop_closing"]["enabled"].get<bool>());
  const eval::TrajectoryEvaluation with_loops = evaluate(dataset, dir + "/closed");
  const eval::TrajectoryEvaluation without = evaluate(dataset, dir + "/open");
  EXPECT_GE(with_loops.coverage, 0.99);
  // When written: three loops, the first moving the map 0.13-0.19 m; APE 3D 0.022-0.030 m closed,
  // 0.073-0.098 m open (two builds of the SLAM).
  EXPECT_LT(with_loops.ape_3d.rmse, 0.05);
  EXPECT_LT(with_loops.ape_3d.rmse, without.ape_3d.rmse) << "the loop takes the seam's error out";
}

// Map merging through place recognition: the same tour with 4 s of black frames from 14 s, so the track
// is lost for good and a second map starts. With the inertial merge off, the second map walks into
// places the first one mapped, is recognized there and merged into the first map's frame: every frame
// has its pose in that frame. Without either merge the first map's frames lose theirs.
TEST(MapMerging, JoinsTheMapStartedAfterALossToTheFirstWhereItRevisitsIt) {
  const std::string dir = test::scratchDir();
  const std::string dataset = loopTourWithTheLightsOut(dir);
  const nlohmann::json report = runVio(dataset, dir + "/merged", {"modules.slam.params.slam.merge_maps=false"});
  const nlohmann::json& slam = report["modules"]["slam"];
  EXPECT_EQ(slam["map_resets"].get<std::size_t>(), 1u) << slam.dump(1);
  EXPECT_EQ(slam["maps_merged"].get<std::size_t>(), 0u) << "the inertial merge is off";
  EXPECT_EQ(slam["loop_closing"]["maps_merged"].get<std::size_t>(), 1u) << slam["loop_closing"].dump(1);
  const eval::TrajectoryEvaluation merged = evaluate(dataset, dir + "/merged");
  EXPECT_GE(merged.coverage, 0.99);
  EXPECT_LT(merged.ape_2d.rmse, 0.4) << slam.dump(1);  // 0.20 m when written (the first map's drift)
  EXPECT_LT(merged.ape_3d.rmse, 0.25) << slam.dump(1);  // 0.13 m

  runVio(dataset, dir + "/apart",
         {"modules.slam.params.slam.merge_maps=false", "modules.slam.params.slam.loop_closing.merge_maps=false"});
  const eval::TrajectoryEvaluation apart = evaluate(dataset, dir + "/apart");
  EXPECT_LT(apart.coverage, 0.9);  // 0.80: the first map's frames are gone
}

TEST(WallDetection, FindsWallsOfTheShortSequenceInThePlanFrame) {
  const std::string run = test::scratchDir() + "/run";
  const nlohmann::json report = runVio(shortSequence(), run, {"modules.walls.params.rescale_with_map=true"}, "walls.yaml");
  const nlohmann::json& walls = report["modules"]["walls"];
  EXPECT_GT(walls["keyframes_fitted"].get<std::size_t>(), 10u);
  EXPECT_EQ(walls["label_images_missing"].get<std::size_t>(), 0u);
  // The IMU refinement 5 s after the initialization rescales a map that holds walls already: with
  // rescale_with_map they scale with it (the SLAM's map_scale changed in its views).
  EXPECT_GE(walls["carried_through_rescales"].get<std::size_t>(), 1u) << report["modules"]["slam"].dump();
  // The photometric check had the keyframes' images of the fits to judge.
  EXPECT_GT(walls["fits_photo_judged"].get<std::size_t>(), 0u) << walls.dump(1);
  eval::EvaluationRequest request;
  request.dataset_dir = shortSequence();
  request.run_dir = run;
  const eval::RunEvaluation e = eval::evaluateRun(request);
  ASSERT_TRUE(e.walls.has_value());
  const eval::WallEvaluation& w = *e.walls;
  EXPECT_GE(w.detection.tp, 2u) << report.dump(1);
  EXPECT_GE(w.detection.precision(), 0.9) << report.dump(1);
  // Every wall names its keyframe, so the detection is also judged apart from the trajectory's drift.
  ASSERT_TRUE(e.walls_at_keyframes.has_value());
  EXPECT_EQ(e.walls_not_placed, 0u);
  EXPECT_GE(e.walls_at_keyframes->detection.tp, 2u);
  EXPECT_GE(e.walls_at_keyframes->detection.precision(), 0.9);
}

// The full pipeline (configs/full.yaml) on the short sequence: a wall is matched to its right plan face and
// the correction is written back. The sequence matches one wall, across which the estimate was already
// within 6 cm, so the run must not get worse (a wrong or runaway correction would show here); the gain
// on the built-in site and the replays is in benchmarks/results/plan_sim.md and plan_replays.md.
TEST(PlanIntegration, CommitsARightMatchAndWritesItBackWithoutHarm) {
  const std::string with_plan = test::scratchDir() + "/full", without = test::scratchDir() + "/no_plan";
  // The first correction waits for the IMU's last scale refinement (15 s after its initialization by
  // default); on this 15 s sequence both runs refine at 2 and 4 s instead.
  const std::vector<std::string> refinements{"modules.slam.params.slam.inertial_refine_after_s=[2,4]"};
  const nlohmann::json report = runVio(shortSequence(), with_plan, refinements, "full.yaml");
  runVio(shortSequence(), without, refinements, "ablations/no_plan.yaml");
  const nlohmann::json& plan = report["modules"]["plan"];
  EXPECT_GE(plan["committed"].get<std::size_t>(), 1u) << plan.dump(1);
  EXPECT_GE(report["modules"]["slam"]["plan_corrections"].get<std::size_t>(), 1u);
  eval::EvaluationRequest request;
  request.dataset_dir = shortSequence();
  request.run_dir = with_plan;
  const eval::RunEvaluation e = eval::evaluateRun(request);
  ASSERT_TRUE(e.walls.has_value());
  EXPECT_GE(e.walls->matching.precision(), 0.9) << plan.dump(1);
  const eval::TrajectoryEvaluation baseline = evaluate(shortSequence(), without);
  EXPECT_GE(e.trajectory.coverage, 0.99);
  EXPECT_LT(e.trajectory.ape_2d.rmse, baseline.ape_2d.rmse + 0.02) << plan.dump(1);
  EXPECT_LT(e.trajectory.ape_3d.rmse, baseline.ape_3d.rmse + 0.02) << plan.dump(1);
}

}  // namespace
}  // namespace mvp
