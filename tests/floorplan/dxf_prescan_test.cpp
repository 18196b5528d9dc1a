#include "floorplan/dxf_prescan.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/floorplan/dxf_builder.hpp"

namespace mvp {
namespace {

TEST(DxfPrescan, ReadsUnitsEntitiesAndLayers) {
  test::DxfBuilder b(5);
  b.beginBlock("B").line("0", {0, 0}, {1, 0}).endBlock();
  b.rectangle("Walls", {0, 0}, {1, 1}).insert("Doors", "B", {0, 0});
  const DxfPrescan scan = prescanDxf(b.str(), "t.dxf");
  EXPECT_EQ(scan.insunits, 5);
  ASSERT_EQ(scan.entities.size(), 3u);
  EXPECT_TRUE(scan.entities[0].in_block);
  EXPECT_EQ(scan.entities[1].type, "LWPOLYLINE");
  EXPECT_EQ(scan.entities[1].layer, "Walls");
  EXPECT_EQ(scan.layers.count("Doors"), 1u);
  EXPECT_EQ(prescanDxf(test::DxfBuilder(-1).line("W", {0, 0}, {1, 0}).str(), "t").insunits, -1);
}

TEST(DxfPrescan, ErrorsNameTheLine) {
  try {
    prescanDxf("0\nSECTION\n2\nENTITIES\n0\nBLOB\n0\nENDSEC\n0\nEOF\n", "t.dxf");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "line 5");
    EXPECT_NE(e.reason().find("BLOB"), std::string::npos);
  }
  EXPECT_THROW(prescanDxf("", "t"), Error);
  EXPECT_THROW(prescanDxf("0\nSECTION\n2\nHEADER\n0\nENDSEC\n0\nEOF\n", "t"), Error);  // no ENTITIES
  EXPECT_THROW(prescanDxf("0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\nsix\n0\nENDSEC\n0\nEOF\n", "t"), Error);
  EXPECT_TRUE(isKnownDxfEntityType("HATCH"));
  EXPECT_FALSE(isKnownDxfEntityType("hatch"));
}

}  // namespace
}  // namespace mvp
