// The `plan_integration` pipeline module driven by hand-made messages: a 10 x 6 m room on a raster plan,
// a walk along its south wall whose estimate drifts away from the wall, and the wall module's confirmed
// wall as each keyframe measured it from where it truly was. The committed association must move the
// drifted keyframes back onto the plan and hand the plan face to the wall module.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/config/config.hpp"
#include "core/geometry/pose4dof.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"
#include "core/pipeline/plan_correction_deltas.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

constexpr int kKeyframes = 30;
constexpr double kWallY = 0.5;  // the south wall's inner face (plan frame)

struct Collector : Emitter {
  void emit(const std::string& topic, MessagePtr message) override { sent[topic].push_back(message); }
  std::map<std::string, std::vector<MessagePtr>> sent;
};

SE3 truePose(int k) { return SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1.5 + 0.25 * k, 2.0, 1.3)); }
// Drift across the wall growing from nothing at the first keyframe (the plan anchor) to 0.3 m.
SE3 driftedPose(int k) {
  return SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.3 * k / (kKeyframes - 1), 0.0)) * truePose(k);
}
// No drift, but the initial pose was turned 4 deg about the first keyframe: the whole estimate is.
const SE3 kInitialTurn = SE3(Eigen::Matrix3d::Identity(), truePose(0).translation()) *
                         SE3(Eigen::Matrix3d(Eigen::AngleAxisd(4.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ())), Eigen::Vector3d::Zero()) *
                         SE3(Eigen::Matrix3d::Identity(), -truePose(0).translation());
SE3 turnedPose(int k) { return kInitialTurn * truePose(k); }

class PlanIntegrationModuleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir();
    std::filesystem::create_directories(dir_ + "/dataset");
    // 11 x 7 m at 1 cm per pixel; walls 0.2 m thick around the room [0.5, 10.5] x [0.5, 6.5].
    cv::Mat plan(700, 1100, CV_8U, cv::Scalar(255));
    cv::rectangle(plan, cv::Rect(30, 30, 1040, 640), cv::Scalar(0), cv::FILLED);
    cv::rectangle(plan, cv::Rect(50, 50, 1000, 600), cv::Scalar(255), cv::FILLED);
    cv::imwrite(dir_ + "/dataset/floorplan.png", plan);
  }

  std::unique_ptr<Module> make(const std::string& params = "{}") {
    std::unique_ptr<Module> module = ModuleRegistry::instance().create("plan_integration", "module");
    config_ = std::make_unique<Config>(Config::fromString(params, dir_ + "/plan.yaml"));
    module->configure(config_->root());
    RunContext context;
    context.dataset_dir = dir_ + "/dataset";
    context.output_dir = dir_;
    module->start(context);
    return module;
  }

  // Keyframe views of the drifted walk, each with every keyframe so far and its two predecessors as
  // covisible; anchored unless `anchored` is false, its scale settled unless `settled` is false.
  void walk(Module& module, Collector& out, bool anchored = true, bool settled = true,
            SE3 (*estimate)(int) = driftedPose) {
    for (int k = 0; k < kKeyframes; ++k) {
      auto view = std::make_shared<MapViewMessage>();
      view->t = 0.5 * k;
      view->map = 1;
      view->inertial = true;
      view->scale_settled = settled;
      view->keyframe = static_cast<std::uint64_t>(k);
      view->T_world_imu = view->T_world_keyframe = estimate(k);
      for (int j = 0; j <= k; ++j) view->keyframe_poses.emplace_back(j, estimate(j));
      for (int j = std::max(0, k - 2); j < k; ++j) view->covisible.push_back(static_cast<std::uint64_t>(j));
      if (anchored) view->T_plan_world = SE3();
      module.process("map_view", view, out);
    }
  }

  // The wall as the SLAM's world has it (through the drifted poses of its observers, keyframes 15-29),
  // each observer's measurement taken from its true pose.
  std::shared_ptr<WallsMessage> southWall() const {
    auto walls = std::make_shared<WallsMessage>();
    walls->t = 0.5 * (kKeyframes - 1);
    walls->map = 1;
    walls->keyframe = kKeyframes - 1;
    ConfirmedWall wall;
    wall.id = 7;
    wall.normal = Eigen::Vector3d::UnitY();
    const double drift = driftedPose(22).translation().y() - truePose(22).translation().y();
    wall.distance = kWallY + drift;
    wall.p0 = {truePose(15).translation().x(), wall.distance};
    wall.p1 = {truePose(kKeyframes - 1).translation().x(), wall.distance};
    for (int k = 15; k < kKeyframes; ++k) {
      wall.measurements.push_back({static_cast<std::uint64_t>(k), Eigen::Vector3d::UnitY(), kWallY - truePose(k).translation().y()});
    }
    walls->walls.push_back(wall);
    return walls;
  }

  // The south wall as the turned estimate has it.
  std::shared_ptr<WallsMessage> southWallTurned() const {
    auto walls = southWall();
    ConfirmedWall& wall = walls->walls.front();
    const Eigen::Vector3d p0 = kInitialTurn * Eigen::Vector3d(wall.p0.x(), kWallY, 0.0);
    const Eigen::Vector3d p1 = kInitialTurn * Eigen::Vector3d(wall.p1.x(), kWallY, 0.0);
    wall.normal = kInitialTurn.rotation() * Eigen::Vector3d::UnitY();
    wall.distance = wall.normal.dot(p0);
    wall.p0 = p0.head<2>();
    wall.p1 = p1.head<2>();
    return walls;
  }

  std::string dir_;
  std::unique_ptr<Config> config_;
};

TEST_F(PlanIntegrationModuleTest, ACommittedMatchMovesTheDriftedKeyframesOntoThePlan) {
  std::unique_ptr<Module> module = make();
  Collector out;
  walk(*module, out);
  module->process("walls", southWall(), out);

  ASSERT_EQ(out.sent["plan_correction"].size(), 1u);
  ASSERT_EQ(out.sent["wall_matches"].size(), 1u);
  const auto& match = static_cast<const WallMatchMessage&>(*out.sent["wall_matches"].front());
  EXPECT_EQ(match.wall, 7);
  EXPECT_NEAR(match.p0.y(), kWallY, 0.02);
  EXPECT_NEAR(match.normal.y(), 1.0, 1e-6);

  const auto& correction = static_cast<const PlanCorrectionMessage&>(*out.sent["plan_correction"].front());
  EXPECT_EQ(correction.map, 1u);
  EXPECT_FALSE(correction.priors.empty());
  // The room's walls are the building's outer walls: the priors say so (the essential graph takes only these).
  for (const PlanPriorTarget& prior : correction.priors) EXPECT_TRUE(prior.exterior);
  // A prior holds its keyframe where the correction wrote it back: at any other pose (Step 1's target)
  // the next local BA would pull it off the propagated, IMU-consistent state.
  std::map<std::uint64_t, SE3> written_back;
  for (const PlanCorrectionMessage::Moved& moved : correction.keyframes) written_back[moved.keyframe] = moved.after;
  for (const PlanPriorTarget& prior : correction.priors) {
    ASSERT_TRUE(written_back.count(prior.keyframe)) << "prior on keyframe " << prior.keyframe << " not written back";
    EXPECT_LT((prior.target.translation() - written_back.at(prior.keyframe).translation()).norm(), 1e-9);
    EXPECT_LT((prior.target.rotation() - written_back.at(prior.keyframe).rotation()).norm(), 1e-9);
  }
  std::vector<std::uint64_t> ids;
  for (int k = 0; k < kKeyframes; ++k) ids.push_back(static_cast<std::uint64_t>(k));
  const std::map<std::uint64_t, SE3> deltas = keyframeDeltas(correction, ids);
  for (int k = 15; k < kKeyframes; ++k) {
    ASSERT_TRUE(deltas.count(k)) << "observer " << k << " not moved";
    const SE3 corrected = deltas.at(k) * driftedPose(k);
    const double before = std::abs(driftedPose(k).translation().y() - truePose(k).translation().y());
    const double after = std::abs(corrected.translation().y() - truePose(k).translation().y());
    // The relative edges keep the estimate's shape, whose drift ramps along the walk: a few cm remain at
    // the window's ends.
    EXPECT_LT(after, 0.06) << "keyframe " << k << " was " << before << " m off the wall";
    EXPECT_LT(after, 0.35 * before) << "keyframe " << k;
    // Along the wall and vertically the keyframes stay where the estimate had them.
    EXPECT_NEAR(corrected.translation().x(), driftedPose(k).translation().x(), 0.02) << "keyframe " << k;
    EXPECT_NEAR(corrected.translation().z(), driftedPose(k).translation().z(), 0.02) << "keyframe " << k;
  }
  const nlohmann::json report = module->report();
  EXPECT_EQ(report["committed"], 1);
  EXPECT_EQ(report["associations"]["accepted"], 1);
  EXPECT_EQ(report["association_time_s"]["count"], 1);
  EXPECT_GT(report["association_time_s"]["max"].get<double>(), 0.0);
  EXPECT_EQ(report["association_time_s"]["median"], report["association_time_s"]["max"]);

  // A committed wall is not associated again.
  module->process("walls", southWall(), out);
  EXPECT_EQ(out.sent["plan_correction"].size(), 1u);
}

TEST_F(PlanIntegrationModuleTest, NothingIsCorrectedBeforeTheMapIsAnchoredOrForAnotherMap) {
  std::unique_ptr<Module> module = make();
  Collector out;
  walk(*module, out, /*anchored=*/false);
  module->process("walls", southWall(), out);
  EXPECT_TRUE(out.sent["plan_correction"].empty());
  EXPECT_EQ(module->report()["walls_before_anchor"], 1);

  walk(*module, out);
  auto other_map = southWall();
  const_cast<WallsMessage&>(*other_map).map = 2;
  module->process("walls", other_map, out);
  EXPECT_TRUE(out.sent["plan_correction"].empty());
}

TEST_F(PlanIntegrationModuleTest, TheFirstCorrectionWaitsForTheSlamsLastRescaling) {
  std::unique_ptr<Module> module = make();
  Collector out;
  walk(*module, out, /*anchored=*/true, /*settled=*/false);
  module->process("walls", southWall(), out);
  EXPECT_TRUE(out.sent["plan_correction"].empty());
  EXPECT_EQ(module->report()["walls_before_scale_settled"], 1);
  walk(*module, out);
  module->process("walls", southWall(), out);
  EXPECT_EQ(out.sent["plan_correction"].size(), 1u);
}

TEST_F(PlanIntegrationModuleTest, AWallWithTooFewObserversWaits) {
  std::unique_ptr<Module> module = make("{min_observers: 20}");
  Collector out;
  walk(*module, out);
  module->process("walls", southWall(), out);  // 15 observers
  EXPECT_TRUE(out.sent["plan_correction"].empty());
}

TEST_F(PlanIntegrationModuleTest, AWallMostlyOffItsFaceIsNotCommitted) {
  std::unique_ptr<Module> module = make();
  Collector out;
  walk(*module, out);
  auto walls = southWall();
  const_cast<WallsMessage&>(*walls).walls.front().p1.x() = 20.0;  // the face ends at 10.5 m
  module->process("walls", walls, out);
  EXPECT_TRUE(out.sent["plan_correction"].empty());
  EXPECT_EQ(module->report()["associations"]["overlap_too_small"], 1);
}

TEST_F(PlanIntegrationModuleTest, WithoutAPlanTheRunGoesOnUncorrected) {
  std::filesystem::remove(dir_ + "/dataset/floorplan.png");
  std::unique_ptr<Module> module = make();
  Collector out;
  walk(*module, out);
  module->process("walls", southWall(), out);
  EXPECT_TRUE(out.sent["plan_correction"].empty());
  EXPECT_EQ(module->report()["plan"], "missing");
}

TEST_F(PlanIntegrationModuleTest, WithoutPropagationOnlyTheTargetsAreWrittenBack) {
  std::unique_ptr<Module> module = make("{propagate: false}");
  Collector out;
  walk(*module, out);
  module->process("walls", southWall(), out);
  ASSERT_EQ(out.sent["plan_correction"].size(), 1u);
  const auto& correction = static_cast<const PlanCorrectionMessage&>(*out.sent["plan_correction"].front());
  EXPECT_EQ(correction.keyframes.size(), correction.priors.size());
}

// Taken as exact, the initial pose turned 4 deg makes every match ask for more than max_turn_deg (2):
// nothing is committed. Known to be off by 5 deg, the first match may turn the map by 3 sigmas, and the
// keyframes come back onto the wall, the first one too.
TEST_F(PlanIntegrationModuleTest, AnInitialPoseKnownToBeOffLetsTheFirstMatchTurnTheMap) {
  {
    std::unique_ptr<Module> module = make();
    Collector out;
    walk(*module, out, true, true, turnedPose);
    module->process("walls", southWallTurned(), out);
    EXPECT_TRUE(out.sent["plan_correction"].empty());
    EXPECT_EQ(module->report()["associations"]["correction_too_large"], 1);
  }
  std::unique_ptr<Module> module = make("{initial_pose_sigma: {xy_m: 0.5, yaw_deg: 5}}");
  Collector out;
  walk(*module, out, true, true, turnedPose);
  module->process("walls", southWallTurned(), out);
  ASSERT_EQ(out.sent["plan_correction"].size(), 1u);
  const auto& correction = static_cast<const PlanCorrectionMessage&>(*out.sent["plan_correction"].front());
  std::vector<std::uint64_t> ids;
  for (int k = 0; k < kKeyframes; ++k) ids.push_back(static_cast<std::uint64_t>(k));
  const std::map<std::uint64_t, SE3> deltas = keyframeDeltas(correction, ids);
  for (int k : {0, 15, 22, kKeyframes - 1}) {
    ASSERT_TRUE(deltas.count(k)) << "keyframe " << k << " not moved";
    const SE3 corrected = deltas.at(k) * turnedPose(k);
    EXPECT_LT(std::abs(corrected.translation().y() - truePose(k).translation().y()), 0.05) << "keyframe " << k;
    EXPECT_NEAR(yawOf(corrected.rotation()), 0.0, 0.5 * M_PI / 180.0) << "keyframe " << k;
  }
}

// With walls facing two ways (6.5 m in all) the start's 4 deg are measured against the plan's directions
// before any match: the first correction carries the turn in its anchor and every keyframe, the first
// one too, lands on the plan's heading and the south wall. One wall alone (3.5 m, the test above) is too
// little to measure a heading from.
TEST_F(PlanIntegrationModuleTest, TheWallsMeasureTheInitialHeadingBeforeTheFirstMatch) {
  std::unique_ptr<Module> module = make("{initial_pose_sigma: {xy_m: 0.5, yaw_deg: 5}}");
  Collector out;
  walk(*module, out, true, true, turnedPose);
  auto walls = southWallTurned();
  ConfirmedWall east;  // the room's east face (x = 10.5, facing -x), seen from the last keyframes
  east.id = 8;
  east.normal = kInitialTurn.rotation() * -Eigen::Vector3d::UnitX();
  const Eigen::Vector3d p0 = kInitialTurn * Eigen::Vector3d(10.5, 1.0, 0.0), p1 = kInitialTurn * Eigen::Vector3d(10.5, 4.0, 0.0);
  east.distance = east.normal.dot(p0);
  east.p0 = p0.head<2>(), east.p1 = p1.head<2>();
  for (int k = 25; k < kKeyframes; ++k) {
    east.measurements.push_back({static_cast<std::uint64_t>(k), -Eigen::Vector3d::UnitX(), -(10.5 - truePose(k).translation().x())});
  }
  const_cast<WallsMessage&>(*walls).walls.push_back(east);
  module->process("walls", walls, out);

  EXPECT_NEAR(module->report()["initial_heading_deg"].get<double>(), -4.0, 0.2);
  ASSERT_FALSE(out.sent["plan_correction"].empty());
  const auto& correction = static_cast<const PlanCorrectionMessage&>(*out.sent["plan_correction"].front());
  EXPECT_NEAR(yawOf(correction.T_plan_world.rotation()), -4.0 * M_PI / 180.0, 0.2 * M_PI / 180.0);
  std::vector<std::uint64_t> ids;
  for (int k = 0; k < kKeyframes; ++k) ids.push_back(static_cast<std::uint64_t>(k));
  const std::map<std::uint64_t, SE3> deltas = keyframeDeltas(correction, ids);
  for (int k : {0, 15, 22, kKeyframes - 1}) {
    const SE3 delta = deltas.count(k) ? deltas.at(k) : SE3();
    const SE3 in_plan = correction.T_plan_world * delta * turnedPose(k);
    EXPECT_LT(std::abs(in_plan.translation().y() - truePose(k).translation().y()), 0.05) << "keyframe " << k;
    EXPECT_NEAR(yawOf(in_plan.rotation()), 0.0, 0.3 * M_PI / 180.0) << "keyframe " << k;
  }
}

TEST_F(PlanIntegrationModuleTest, BadParametersAreErrors) {
  EXPECT_THROW(make("{plan: /etc/floorplan.png}"), Error);
  EXPECT_THROW(make("{min_observers: 0}"), Error);
  EXPECT_THROW(make("{initial_pose_sigma: {yaw_deg: 100}}"), Error);
  EXPECT_THROW(make("{initial_pose_sigma: {xy_m: -1}}"), Error);
  EXPECT_THROW(make("{heading_alignment: {sigma_deg: 0}}"), Error);
}

}  // namespace
}  // namespace mvp
