// The `wall_detection` pipeline module driven by hand-made map views of a 12 x 8 m room: labels are
// looked up in the dataset's label images at each observation's pixel, walls are fitted at keyframes,
// carried to the final keyframe poses and written to walls.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "core/config/config.hpp"
#include "core/error.hpp"
#include "core/io/json_file.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

constexpr int kWallLabel = 199;   // COCO panoptic wall-other-merged
constexpr int kFloorLabel = 190;  // floor-other-merged
// The label images: the left half of the image is wall, the right half floor.
const Eigen::Vector2d kWallPixel(10, 20), kFloorPixel(70, 20);

struct Room {
  std::vector<Eigen::Vector3d> points;
  std::vector<bool> on_wall;
};

Room room() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Room r;
  auto add = [&](const Eigen::Vector3d& p, bool wall) {
    r.points.push_back(p);
    r.on_wall.push_back(wall);
  };
  for (int i = 0; i < 150; ++i) {
    add({12 * u(rng), 0.0, 3 * u(rng)}, true);
    add({12 * u(rng), 8.0, 3 * u(rng)}, true);
    add({0.0, 8 * u(rng), 3 * u(rng)}, true);
    add({12.0, 8 * u(rng), 3 * u(rng)}, true);
    add({12 * u(rng), 8 * u(rng), 0.0}, false);
  }
  return r;
}

struct Collector : Emitter {
  void emit(const std::string&, MessagePtr) override {}
};

class WallDetectionModuleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir();
    std::filesystem::create_directories(dir_ + "/dataset/cam0/labels");
    std::filesystem::create_directories(dir_ + "/run");
    rig_.cameras.resize(1);
    rig_.cameras[0].name = "cam0";
  }

  std::unique_ptr<Module> make(const std::string& params) {
    std::unique_ptr<Module> module = ModuleRegistry::instance().create("wall_detection", "module");
    config_ = std::make_unique<Config>(Config::fromString(params, dir_ + "/walls.yaml"));
    module->configure(config_->root());
    return module;
  }

  void start(Module& module) {
    RunContext context;
    context.dataset_dir = dir_ + "/dataset";
    context.output_dir = dir_ + "/run";
    context.rig = &rig_;
    module.start(context);
  }

  void writeLabels(std::int64_t stamp_ns) {
    cv::Mat labels(40, 80, CV_16U, cv::Scalar(kFloorLabel));
    labels.colRange(0, 40).setTo(kWallLabel);
    cv::imwrite(dir_ + "/dataset/cam0/labels/" + std::to_string(stamp_ns) + ".png", labels);
  }

  // A walk around the room's middle, 3 frames per keyframe; every pose is `T_drift` * the true one, as
  // a drifted SLAM world would have it, with every length times `scale` (a map whose IMU refinements
  // are still to come). Returns the keyframes' true poses.
  std::vector<std::pair<std::uint64_t, SE3>> walk(Module& module, const SE3& T_drift, std::uint64_t map = 1,
                                                  double scale = 1.0) {
    const Room r = room();
    std::vector<Eigen::Vector3d> viewing_sum(r.points.size(), Eigen::Vector3d::Zero());
    std::vector<std::pair<std::uint64_t, SE3>> keyframes;
    Collector out;
    for (int frame = 0; frame < 72; ++frame) {
      const double a = 2 * M_PI * frame / 72.0;
      const SE3 T_true(Eigen::Matrix3d::Identity(), Eigen::Vector3d(6 + 3.5 * std::cos(a), 4 + 2 * std::sin(a), 1.3));
      const SE3 T_map = T_drift * SE3(T_true.rotation(), scale * T_true.translation());
      const std::int64_t stamp = 1000000000LL + frame * 100000000LL;
      writeLabels(stamp);
      auto view = std::make_shared<MapViewMessage>();
      view->t = 1.0 + 0.1 * frame;
      view->map = map;
      view->inertial = true;
      view->T_world_imu = T_map;
      view->stamps_ns = {stamp};
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        if ((r.points[i] - T_true.translation()).norm() > 7.0) continue;
        viewing_sum[i] += (r.points[i] - T_true.translation()).normalized();  // from the camera to the point
        view->observations.push_back({i, 0, r.on_wall[i] ? kWallPixel : kFloorPixel, T_drift * (scale * r.points[i]),
                                      T_drift.rotation() * viewing_sum[i].normalized()});
      }
      if (frame % 3 == 2) {
        view->keyframe = static_cast<std::uint64_t>(frame);
        view->T_world_keyframe = view->T_world_imu;
        for (std::size_t i = 0; i < r.points.size(); ++i) view->local_points.push_back({i, T_drift * (scale * r.points[i])});
        keyframes.emplace_back(*view->keyframe, T_true);
      }
      module.process("map_view", view, out);
    }
    return keyframes;
  }

  nlohmann::json finish(Module& module, std::uint64_t map, const std::vector<std::pair<std::uint64_t, SE3>>& poses) {
    auto final_poses = std::make_shared<KeyFramePosesMessage>();
    final_poses->map = map;
    final_poses->T_world_imu = poses;
    Collector out;
    module.process("keyframe_poses", final_poses, out);
    module.finish(out);
    return readJsonFile(dir_ + "/run/walls.json");
  }

  std::string dir_;
  Rig rig_;
  std::unique_ptr<Config> config_;
};

// Whether a written wall lies on one of the room's four walls (within 5 cm).
bool onRoomWall(const nlohmann::json& wall) {
  const Eigen::Vector2d p0(wall["p0"][0].get<double>(), wall["p0"][1].get<double>());
  const Eigen::Vector2d p1(wall["p1"][0].get<double>(), wall["p1"][1].get<double>());
  const auto near = [](double a, double b) { return std::abs(a - b) < 0.05; };
  return (near(p0.y(), p1.y()) && (near(p0.y(), 0) || near(p0.y(), 8))) ||
         (near(p0.x(), p1.x()) && (near(p0.x(), 0) || near(p0.x(), 12)));
}

// The confirmed walls written, each expected on one of the room's walls.
int confirmedOnRoomWalls(const nlohmann::json& walls) {
  int confirmed = 0;
  for (const auto& wall : walls) {
    if (wall["state"] != "confirmed") continue;
    ++confirmed;
    EXPECT_TRUE(onRoomWall(wall)) << wall.dump();
  }
  return confirmed;
}

TEST_F(WallDetectionModuleTest, WallsFollowTheLabelImagesAndEndAtTheFinalKeyFramePoses) {
  auto module = make("segmenter: {type: dataset_labels}\n");
  start(*module);
  // The SLAM world is off by a yaw and a shift; the final keyframe poses (the plan frame) are the truth.
  const SE3 T_drift(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d(1.0, -2.0, 0.0));
  const auto keyframes = walk(*module, T_drift);
  const nlohmann::json walls = finish(*module, 1, keyframes)["walls"];
  EXPECT_EQ(confirmedOnRoomWalls(walls), 4);
  const nlohmann::json report = module->report();
  EXPECT_EQ(report["frames_labelled"], 72);
  EXPECT_EQ(report["keyframes_fitted"], 24);
  EXPECT_EQ(report["label_images_missing"], 0);
}

TEST_F(WallDetectionModuleTest, WallsWhoseBestKeyFrameWasCulledMoveWithItsSurvivingNeighbour) {
  auto module = make("segmenter: {type: dataset_labels}\n");
  start(*module);
  const SE3 T_drift(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d(1.0, -2.0, 0.0));
  const auto keyframes = walk(*module, T_drift);
  // The SLAM culled every keyframe but the first: each wall moves as that one did.
  const nlohmann::json walls = finish(*module, 1, {keyframes.front()})["walls"];
  EXPECT_EQ(confirmedOnRoomWalls(walls), 4);
  EXPECT_EQ(module->report()["walls_not_carried"], 0);
}

TEST_F(WallDetectionModuleTest, WallsSeenBeforeAnImuRescalingScaleWithTheMap) {
  auto module = make("segmenter: {type: dataset_labels}\nrescale_with_map: true\n");
  start(*module);
  // The map is 10 % short until a refinement rescales it, at a keyframe view with no new points: from
  // then on it is the truth, and the walls fitted before are carried to it.
  const auto keyframes = walk(*module, SE3(), 1, 0.9);
  auto view = std::make_shared<MapViewMessage>();
  view->t = 9.0;
  view->map = 1;
  view->inertial = true;
  view->stamps_ns = {-1};
  view->keyframe = 100;
  view->keyframe_poses = keyframes;
  view->map_scale = 1.0 / 0.9;
  Collector out;
  module->process("map_view", view, out);
  EXPECT_EQ(module->report()["carried_through_rescales"], 1);
  EXPECT_EQ(confirmedOnRoomWalls(finish(*module, 1, keyframes)["walls"]), 4);
}

TEST_F(WallDetectionModuleTest, FloorLabelsMakeNoWalls) {
  // With the wall label value unmapped, nothing is wall.
  auto module = make("segmenter: {type: dataset_labels, classes: {floor: [190]}}\n");
  start(*module);
  const auto keyframes = walk(*module, SE3());
  EXPECT_TRUE(finish(*module, 1, keyframes)["walls"].empty());
}

TEST_F(WallDetectionModuleTest, WallsOfAMapTheRunDidNotEndInAreGivenUp) {
  auto module = make("segmenter: {type: dataset_labels}\n");
  start(*module);
  const auto keyframes = walk(*module, SE3(), 1);
  EXPECT_TRUE(finish(*module, 2, {})["walls"].empty());
  EXPECT_GT(module->report()["walls_given_up_with_their_map"].get<int>(), 0);
  EXPECT_FALSE(keyframes.empty());
}

TEST_F(WallDetectionModuleTest, ViewsBeforeGravityAreNotUsed) {
  auto module = make("segmenter: {type: dataset_labels}\n");
  start(*module);
  auto view = std::make_shared<MapViewMessage>();
  view->inertial = false;
  view->stamps_ns = {1};
  view->keyframe = 1;
  Collector out;
  module->process("map_view", view, out);
  EXPECT_EQ(module->report()["frames_before_gravity"], 1);
  EXPECT_EQ(module->report()["keyframes_fitted"], 0);
}

TEST_F(WallDetectionModuleTest, BadParametersAndDatasetsAreErrors) {
  EXPECT_THROW(make("segmenter: {type: dataset_labels}\nfile: ../escape.json\n"), Error);
  EXPECT_THROW(make("file: walls.json\n"), Error);  // no segmenter
  EXPECT_THROW(make("segmenter: {type: magic}\n"), Error);
  auto module = make("segmenter: {type: dataset_labels}\n");
  RunContext context;
  context.dataset_dir = dir_ + "/no_such_dataset";
  context.output_dir = dir_ + "/run";
  context.rig = &rig_;
  EXPECT_THROW(module->start(context), Error);
}

}  // namespace
}  // namespace mvp
