#include "floorplan/dxf_plan_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "floorplan/floor_plan_loader.hpp"
#include "tests/floorplan/dxf_builder.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

using test::DxfBuilder;

int countFacing(const FloorPlan& plan, const Eigen::Vector2d& normal, const Eigen::Vector2d& near, double tol = 0.02) {
  int n = 0;
  for (const auto& f : plan.faces) n += f.normal.dot(normal) > 0.99 && f.distanceToSegment(near) < tol;
  return n;
}

std::string expectError(const std::string& dxf, const PlanSidecar& sidecar = {}) {
  try {
    dxfPlanFromText(dxf, "test.dxf", sidecar);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(DxfPlanLoader, ClosedOutlineGivesOneFacePerSideWithOutwardNormals) {
  // A 4 m x 0.2 m wall on the exterior layer.
  const std::string dxf = DxfBuilder().rectangle("010 Aussenwände", {0, 0}, {4, 0.2}).str();
  const FloorPlan plan = dxfPlanFromText(dxf, "test.dxf", {});
  EXPECT_EQ(countFacing(plan, {0, 1}, {2, 0.2}), 1);
  EXPECT_EQ(countFacing(plan, {0, -1}, {2, 0.0}), 1);
  EXPECT_EQ(countFacing(plan, {0, -1}, {2, 0.2}), 0);  // no face pointing into the wall body
  for (const auto& f : plan.faces) EXPECT_EQ(f.wall_class, WallClass::Exterior);
  EXPECT_TRUE(plan.isWall(2.0, 0.1));
  EXPECT_FALSE(plan.isWall(2.0, 0.5));
}

TEST(DxfPlanLoader, LoneLineGetsBothFacesAndUnitsScale) {
  // A 3 m line in millimetres on an interior layer: a wall drawn as one line has two faces.
  const std::string dxf = DxfBuilder(4).line("015 Innenwände", {0, 0}, {3000, 0}).str();
  const FloorPlan plan = dxfPlanFromText(dxf, "test.dxf", {});
  ASSERT_EQ(plan.faces.size(), 2u);
  EXPECT_NEAR(plan.faces[0].length(), 3.0, 1e-6);
  EXPECT_NEAR(plan.faces[0].normal.dot(plan.faces[1].normal), -1.0, 1e-9);
  EXPECT_EQ(plan.faces[0].wall_class, WallClass::Interior);
}

TEST(DxfPlanLoader, NestedRotatedInsertsAndCirclesAndBulges) {
  // Block WALL: a 2 m x 0.2 m outline; block PAIR inserts WALL twice; PAIR is placed rotated by 90 deg.
  DxfBuilder b;
  b.beginBlock("WALL").rectangle("0", {0, 0}, {2, 0.2}).endBlock();
  b.beginBlock("PAIR").insert("0", "WALL", {0, 0}).insert("0", "WALL", {0, 3}).endBlock();
  b.insert("015 Innenwände", "PAIR", {10, 0}, 90.0);
  b.circle("020 Stützen", {20, 20}, 0.25);
  // A closed outline with a semicircular end (bulge 1 = 180 degrees) on the exterior layer.
  b.lwpolyline("010 Aussenwände", {{30, 0}, {33, 0}, {33, 0.4}, {30, 0.4}}, true, {0, 1, 0, 0});
  const FloorPlan plan = dxfPlanFromText(b.str(), "test.dxf", {});
  // Rotated by 90 deg about (10, 0): the first wall spans x 9.8..10, y 0..2, faces +-x.
  EXPECT_EQ(countFacing(plan, {1, 0}, {10.0, 1.0}), 1);
  EXPECT_EQ(countFacing(plan, {-1, 0}, {9.8, 1.0}), 1);
  // The second copy is 3 m along the block's y, i.e. at x 6.8..7 in the plan.
  EXPECT_EQ(countFacing(plan, {1, 0}, {7.0, 1.0}), 1);
  for (const auto& f : plan.faces) {
    if (f.midpoint().x() < 12) {
      EXPECT_EQ(f.wall_class, WallClass::Interior);  // layer "0" takes the INSERT's
    }
  }
  EXPECT_TRUE(plan.isWall(20.0, 20.0));     // column body
  EXPECT_TRUE(plan.isWall(33.15, 0.2));     // inside the bulge arc (radius 0.2 around (33, 0.2))
  EXPECT_FALSE(plan.isWall(33.3, 0.2));
}

TEST(DxfPlanLoader, SidecarLayerTableAndUnitsOverride) {
  const std::string dxf = DxfBuilder(0).rectangle("MyWalls", {0, 0}, {400, 20}).str();
  EXPECT_NE(expectError(dxf).find("no units"), std::string::npos);
  const PlanSidecar sidecar = parsePlanSidecar("dxf_units: cm\nlayers: {map: [{name: MyWalls, class: interior}]}\n", "side");
  const FloorPlan plan = dxfPlanFromText(dxf, "test.dxf", sidecar);
  EXPECT_NEAR(totalLength(plan.faces), 8.0, 0.05);  // the two long faces; the 20 cm ends are too short
}

TEST(DxfPlanLoader, MalformedFilesGiveClearErrors) {
  const std::string good = DxfBuilder().rectangle("Walls", {0, 0}, {4, 0.2}).str();
  EXPECT_NE(expectError(good.substr(0, good.size() / 2)).find("truncated"), std::string::npos);
  EXPECT_NE(expectError(DxfBuilder().raw("0\nFLUXCAPACITOR\n8\nWalls\n").str()).find("unknown DXF entity"),
            std::string::npos);
  EXPECT_NE(expectError(DxfBuilder().rectangle("Furniture", {0, 0}, {4, 0.2}).str()).find("no geometry on any wall layer"),
            std::string::npos);
  EXPECT_NE(expectError(DxfBuilder(7).rectangle("Walls", {0, 0}, {4, 0.2}).str()).find("not a floor-plan unit"),
            std::string::npos);
  // Metres declared, but drawn as if in mm: a 40 km building.
  EXPECT_NE(expectError(DxfBuilder(6).rectangle("Walls", {0, 0}, {40000, 200}).str()).find("absurd"), std::string::npos);
  EXPECT_NE(expectError(DxfBuilder().insert("Walls", "NOPE", {0, 0}).str()).find("undefined block"), std::string::npos);
  EXPECT_NE(expectError("0\nSECTION\n2\nHEADER\nxx\nfoo\n0\nEOF\n").find("integer DXF group code"), std::string::npos);
  EXPECT_NE(expectError(DxfBuilder().raw("0\nSPLINE\n8\nWalls\n").str()).find("unsupported SPLINE"), std::string::npos);
}

TEST(DxfPlanLoader, RecursiveBlocksAreAnError) {
  DxfBuilder b;
  b.beginBlock("LOOP").insert("0", "LOOP", {1, 0}).line("0", {0, 0}, {1, 0}).endBlock();
  b.insert("Walls", "LOOP", {0, 0});
  EXPECT_NE(expectError(b.str()).find("nested deeper"), std::string::npos);
}

TEST(DxfPlanLoader, RealDxfFilesLoad) {
  MVP_SHARED_DATA_OR_SKIP(hilti, "hilti2026-floor1-dxf/floor_1.dxf");
  const FloorPlan plan = loadFloorPlan(hilti);
  int counts[3] = {0, 0, 0};
  for (const auto& f : plan.faces) ++counts[static_cast<int>(f.wall_class)];
  EXPECT_GT(counts[0], 50);
  EXPECT_GT(counts[1], 10);
  EXPECT_GT(counts[2], 4);
  // DXF extents x -44.95..-1.36, y 1.05..34.29 (SOURCE.md).
  for (const auto& f : plan.faces) {
    EXPECT_GT(f.p0.x(), -45.1);
    EXPECT_LT(f.p0.x(), -1.2);
  }
  for (const char* name : {"MIT_MediaLab_E14-15_L3.dxf", "Learning_Center_building.dxf", "Grand_Hotel_Dieu_Lyon_building.dxf"}) {
    MVP_SHARED_DATA_OR_SKIP(path, std::string("building-dxf-samples/") + name);
    DxfPlanOptions coarse;  // 5 cm keeps these 100 m+ buildings fast in tests (and under sanitizers)
    coarse.raster_resolution_m = 0.05;
    const FloorPlan sample = loadDxfPlan(path, coarse);
    EXPECT_GT(sample.faces.size(), 20u) << name;
    const Eigen::Vector2d span = sample.rasterMax() - sample.rasterMin();
    EXPECT_GT(span.maxCoeff(), 10.0) << name;   // cm / mm converted: tens of metres, not km or mm
    EXPECT_LT(span.maxCoeff(), 1000.0) << name;
  }
}

}  // namespace
}  // namespace mvp
