#include "floorplan/plan_sidecar.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace mvp {
namespace {

TEST(PlanSidecar, ReadsEveryKey) {
  const PlanSidecar s = parsePlanSidecar(
      "resolution: 0.05\norigin: [1.5, -2]\ndxf_units: mm\n"
      "layers: {default: interior, map: [{name: A, class: exterior}]}\n"
      "georeference: {latitude_deg: 47.1, longitude_deg: 9.5, height_m: 450, heading_deg: 30}\n",
      "s.yaml");
  EXPECT_DOUBLE_EQ(*s.resolution_m, 0.05);
  EXPECT_TRUE(s.origin_m->isApprox(Eigen::Vector2d(1.5, -2)));
  EXPECT_DOUBLE_EQ(*s.dxf_unit_m, 0.001);
  EXPECT_EQ(s.layers->roleOf("A"), LayerRole::Exterior);
  EXPECT_EQ(s.layers->roleOf("B"), LayerRole::Interior);
  EXPECT_DOUBLE_EQ(s.georeference->heading_deg, 30.0);
}

TEST(PlanSidecar, EmptyIsFineAndPathFollowsThePlanName) {
  const PlanSidecar s = parsePlanSidecar("", "s.yaml");
  EXPECT_FALSE(s.resolution_m);
  EXPECT_FALSE(s.layers);
  EXPECT_EQ(sidecarPathFor("/a/b/floor_1.png"), "/a/b/floor_1.yaml");
  EXPECT_EQ(sidecarPathFor("plan.dxf"), "plan.yaml");
}

TEST(PlanSidecar, RejectsTyposBadValuesAndNonMaps) {
  EXPECT_THROW(parsePlanSidecar("resolutoin: 0.01\n", "s"), Error);
  EXPECT_THROW(parsePlanSidecar("resolution: -1\n", "s"), Error);
  EXPECT_THROW(parsePlanSidecar("origin: [1, 2, 3]\n", "s"), Error);
  EXPECT_THROW(parsePlanSidecar("dxf_units: furlong\n", "s"), Error);
  EXPECT_THROW(parsePlanSidecar("georeference: {latitude_deg: 95, longitude_deg: 0}\n", "s"), Error);
  EXPECT_THROW(parsePlanSidecar("layers: {map: [{name: A, class: roof}]}\n", "s"), Error);
  EXPECT_THROW(parsePlanSidecar("- 1\n- 2\n", "s"), Error);
  EXPECT_THROW(parsePlanSidecar("resolution: [\n", "s"), Error);
}

}  // namespace
}  // namespace mvp
