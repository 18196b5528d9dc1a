#include "floorplan/georeference.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>

namespace mvp {
namespace {

// Plan axes turned by the heading into east/north: heading h is clockwise from north to plan +y.
Eigen::Vector2d planToEastNorth(double heading_deg, const Eigen::Vector2d& p) {
  const double h = heading_deg * M_PI / 180.0;
  return {p.x() * std::cos(h) + p.y() * std::sin(h), -p.x() * std::sin(h) + p.y() * std::cos(h)};
}

Eigen::Vector2d eastNorthToPlan(double heading_deg, const Eigen::Vector2d& en) {
  const double h = heading_deg * M_PI / 180.0;
  return {en.x() * std::cos(h) - en.y() * std::sin(h), en.x() * std::sin(h) + en.y() * std::cos(h)};
}

}  // namespace

GeoPoint planToGeographic(const Georeference& geo, const Eigen::Vector3d& p_plan) {
  const GeographicLib::LocalCartesian enu(geo.latitude_deg, geo.longitude_deg, geo.height_m);
  const Eigen::Vector2d en = planToEastNorth(geo.heading_deg, p_plan.head<2>());
  GeoPoint out;
  enu.Reverse(en.x(), en.y(), p_plan.z(), out.latitude_deg, out.longitude_deg, out.height_m);
  return out;
}

Eigen::Vector3d geographicToPlan(const Georeference& geo, const GeoPoint& point) {
  const GeographicLib::LocalCartesian enu(geo.latitude_deg, geo.longitude_deg, geo.height_m);
  double e = 0.0, n = 0.0, u = 0.0;
  enu.Forward(point.latitude_deg, point.longitude_deg, point.height_m, e, n, u);
  const Eigen::Vector2d xy = eastNorthToPlan(geo.heading_deg, {e, n});
  return {xy.x(), xy.y(), u};
}

double normalGravityMagnitude(const Georeference& geo) {
  double gamma_y = 0.0, gamma_z = 0.0;
  // Gravity() returns the potential; the acceleration is the (gamma_y, gamma_z) vector in the meridian plane.
  GeographicLib::NormalGravity::WGS84().Gravity(geo.latitude_deg, geo.height_m, gamma_y, gamma_z);
  return std::hypot(gamma_y, gamma_z);
}

}  // namespace mvp
