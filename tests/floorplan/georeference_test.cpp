#include "floorplan/georeference.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

TEST(Georeference, OriginMapsToItsCoordinatesAndRoundTrips) {
  const Georeference geo{47.0, 9.5, 450.0, 30.0};
  const GeoPoint o = planToGeographic(geo, Eigen::Vector3d::Zero());
  EXPECT_NEAR(o.latitude_deg, 47.0, 1e-9);
  EXPECT_NEAR(o.longitude_deg, 9.5, 1e-9);
  const Eigen::Vector3d p(35.0, -12.0, 3.0);
  EXPECT_TRUE(geographicToPlan(geo, planToGeographic(geo, p)).isApprox(p, 1e-6));
}

TEST(Georeference, HeadingTurnsThePlanYAxisFromNorth) {
  // Heading 90: plan +y points east, so 100 m along +y keeps the latitude and raises the longitude.
  const GeoPoint g = planToGeographic({47.0, 9.5, 0.0, 90.0}, {0.0, 100.0, 0.0});
  EXPECT_NEAR(g.latitude_deg, 47.0, 1e-6);
  EXPECT_GT(g.longitude_deg, 9.5);
  const GeoPoint north = planToGeographic({47.0, 9.5, 0.0, 0.0}, {0.0, 100.0, 0.0});
  EXPECT_NEAR(north.longitude_deg, 9.5, 1e-9);
  EXPECT_NEAR((north.latitude_deg - 47.0) * 111132.0, 100.0, 0.5);  // ~111.13 km per degree there
}

TEST(Georeference, NormalGravityGrowsTowardsThePolesAndFallsWithHeight) {
  const double equator = normalGravityMagnitude({0.0, 0.0, 0.0, 0.0});
  const double pole = normalGravityMagnitude({90.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(equator, 9.7803, 1e-3);
  EXPECT_NEAR(pole, 9.8322, 1e-3);
  EXPECT_LT(normalGravityMagnitude({47.0, 9.5, 1000.0, 0.0}), normalGravityMagnitude({47.0, 9.5, 0.0, 0.0}));
}

}  // namespace
}  // namespace mvp
