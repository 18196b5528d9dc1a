#include "semantics/semantic_class.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sim/semantic_classes.hpp"

namespace mvp {
namespace {

TEST(ClassTable, CocoPanopticMapsTheWallFloorAndCeilingCategories) {
  const ClassTable table = ClassTable::cocoPanoptic();
  for (int wall : {171, 175, 176, 177, 199}) EXPECT_EQ(table.classOf(wall), SemanticClass::Wall) << wall;
  EXPECT_EQ(table.classOf(118), SemanticClass::Floor);
  EXPECT_EQ(table.classOf(190), SemanticClass::Floor);
  EXPECT_EQ(table.classOf(186), SemanticClass::Ceiling);
  EXPECT_EQ(table.classOf(0), SemanticClass::Unknown);
  EXPECT_EQ(table.classOf(1), SemanticClass::Other);  // person
}

TEST(ClassTable, ReadsWhatTheSimulatorWrites) {
  const ClassTable table = ClassTable::cocoPanoptic();
  EXPECT_EQ(table.classOf(sim::coco::kWall), SemanticClass::Wall);
  EXPECT_EQ(table.classOf(sim::coco::kFloor), SemanticClass::Floor);
  EXPECT_EQ(table.classOf(sim::coco::kCeiling), SemanticClass::Ceiling);
  EXPECT_EQ(table.classOf(sim::coco::kBuildingOther), SemanticClass::Column);
  EXPECT_EQ(table.classOf(sim::coco::kCardboard), SemanticClass::Other);
  EXPECT_EQ(table.classOf(sim::coco::kVoid), SemanticClass::Unknown);
}

TEST(ClassTable, FromConfigMapsListedLabelsAndRejectsDuplicates) {
  const Config config = Config::fromString("wall: [3, 4]\nfloor: [5]\nvoid: [255]\n", "classes.yaml");
  const ClassTable table = ClassTable::fromConfig(config.root());
  EXPECT_EQ(table.classOf(3), SemanticClass::Wall);
  EXPECT_EQ(table.classOf(5), SemanticClass::Floor);
  EXPECT_EQ(table.classOf(255), SemanticClass::Unknown);
  EXPECT_EQ(table.classOf(199), SemanticClass::Other);
  EXPECT_THROW(ClassTable::fromConfig(Config::fromString("wall: [3]\nfloor: [3]\n", "c.yaml").root()), Error);
  EXPECT_THROW(ClassTable::fromConfig(Config::fromString("wall: [-1]\n", "c.yaml").root()), Error);
}

}  // namespace
}  // namespace mvp
