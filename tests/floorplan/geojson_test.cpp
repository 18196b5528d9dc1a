#include "floorplan/geojson.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

TEST(GeoJson, FacesAndTrajectoryAreLineStringsInLonLatOrder) {
  const Georeference geo{47.0, 9.5, 400.0, 0.0};
  WallFace f;
  f.id = 7, f.wall_class = WallClass::Exterior, f.p0 = {0, 0}, f.p1 = {10, 0};
  const auto faces = facesToGeoJson({f}, geo);
  EXPECT_EQ(faces["type"], "FeatureCollection");
  const auto& feature = faces["features"][0];
  EXPECT_EQ(feature["geometry"]["type"], "LineString");
  EXPECT_EQ(feature["properties"]["class"], "exterior");
  EXPECT_NEAR(feature["geometry"]["coordinates"][0][0].get<double>(), 9.5, 1e-9);   // longitude first
  EXPECT_NEAR(feature["geometry"]["coordinates"][0][1].get<double>(), 47.0, 1e-9);
  EXPECT_GT(feature["geometry"]["coordinates"][1][0].get<double>(), 9.5);           // +x is east at heading 0
  const auto traj = trajectoryToGeoJson({{1.0, {0, 0, 0}}, {2.0, {0, 5, 0}}}, geo);
  EXPECT_EQ(traj["features"][0]["geometry"]["coordinates"].size(), 2u);
  EXPECT_EQ(traj["features"][0]["properties"]["t_end"], 2.0);
}

}  // namespace
}  // namespace mvp
