#include "floorplan/layer_table.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

TEST(LayerTable, BuiltinCoversTheHiltiLayersAndGenericWalls) {
  const LayerTable t = LayerTable::builtinDefault();
  EXPECT_EQ(t.roleOf("010 Aussenwände"), LayerRole::Exterior);
  EXPECT_EQ(t.roleOf("015 Innenwände"), LayerRole::Interior);
  EXPECT_EQ(t.roleOf("020 Stützen"), LayerRole::Column);
  EXPECT_EQ(t.roleOf("019 Vormauerungen"), LayerRole::Interior);
  EXPECT_EQ(t.roleOf("010 Fenster"), LayerRole::Exterior);
  EXPECT_EQ(t.roleOf("Walls"), LayerRole::Wall);
  EXPECT_EQ(t.roleOf("WALLS"), LayerRole::Wall);  // ASCII case does not matter
  EXPECT_EQ(t.roleOf("Offices"), LayerRole::Ignore);
  EXPECT_EQ(toString(LayerRole::Column), "column");
}

}  // namespace
}  // namespace mvp
