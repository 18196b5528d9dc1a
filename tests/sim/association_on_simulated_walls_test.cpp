// The drift-aware association on the simulator's ground-truth walls: the demo site's as-built walls (some
// planned walls not built, others a few centimetres off, door cuts) seen along its tour under a ~1% drift.
// The floor-plan issue's bar: precision >= 98%, recall >= 90%.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/error.hpp"
#include "floorplan/association_sequence_check.hpp"
#include "sim/scenario.hpp"
#include "sim/simulated_site.hpp"
#include "sim/walls_ground_truth.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::sim {
namespace {

std::vector<TrajectorySample> planPositions(const SimulatedSite& site) {
  std::vector<TrajectorySample> samples;
  for (const StampedPose& pose : site.groundTruth()) samples.push_back({pose.t, pose.pose.translation().head<2>()});
  return samples;
}

TEST(AssociationOnSimulatedWalls, DemoSiteMeetsPrecisionAndRecallUnderOnePercentDrift) {
  Scenario scenario = loadScenario(std::string(MVP_SOURCE_DIR) + "/configs/scenarios/demo.yaml");
  SequenceCheckResult total;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    scenario.seed = seed;  // a different as-built site and tour each time
    const SimulatedSite site = buildSimulatedSite(scenario, test::scratchDir());
    const nlohmann::json walls_gt = wallsGroundTruth(site.planned, site.as_built, site.model, WallVisibility{});
    ASSERT_GT(site.removed_faces, 0) << "the demo's as-built site should miss some planned walls";
    const SequenceSite seen = simulatedSite(site.planned, site.as_built, walls_gt, "demo walls_gt");
    ASSERT_LT(seen.walls.size(), site.planned.faces.size());
    SequenceCheckOptions options;
    options.seed = static_cast<std::uint32_t>(seed);
    total.add(runAssociationSequenceCheck(site.planned, seen, planPositions(site), AssociationParams{}, options));
  }
  std::printf("demo walls: detected %d accepted %d correct %d (P %.3f R %.3f), max drift %.2f m over %.0f m\n",
              total.detected, total.accepted, total.correct, total.precision(), total.recall(), total.max_drift_m,
              total.travelled_m);
  EXPECT_GE(total.detected, 20);
  EXPECT_GE(total.precision(), 0.98) << total.correct << " of " << total.accepted << " accepted are correct";
  EXPECT_GE(total.recall(), 0.90) << total.correct << " of " << total.detected << " detected";
  EXPECT_GT(total.max_drift_m, 0.05);  // the drift was there to be coped with
}

TEST(AssociationOnSimulatedWalls, RejectsAWallWhosePlanFaceIsUnknown) {
  FloorPlan plan;
  const nlohmann::json walls_gt = {{"walls", {{{"id", 7}, {"p0", {0, 0}}, {"p1", {1, 0}}, {"normal", {0, 1}}}}}};
  EXPECT_THROW(simulatedSite(plan, plan, walls_gt, "walls_gt.json"), Error);
}

}  // namespace
}  // namespace mvp::sim
