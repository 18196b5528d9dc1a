#pragma once
// Optional georeference of a plan (from its sidecar YAML): where the plan origin is on the WGS84
// ellipsoid and how the plan is turned. Gives geographic coordinates of plan points (GeoJSON export) and
// the site's normal-gravity magnitude for the IMU model.
#include <Eigen/Core>

namespace mvp {

struct Georeference {
  double latitude_deg = 0.0;   // of the plan origin (0, 0)
  double longitude_deg = 0.0;
  double height_m = 0.0;       // ellipsoidal height of the floor
  double heading_deg = 0.0;    // clockwise angle from geographic north to the plan's +y axis
};

struct GeoPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double height_m = 0.0;
};

// Plan metres (x, y, z up) to WGS84 latitude/longitude/height.
GeoPoint planToGeographic(const Georeference& geo, const Eigen::Vector3d& p_plan);
// WGS84 geographic to plan metres; inverse of planToGeographic.
Eigen::Vector3d geographicToPlan(const Georeference& geo, const GeoPoint& point);
// Magnitude of WGS84 normal gravity (m/s^2) at the georeferenced site.
double normalGravityMagnitude(const Georeference& geo);

}  // namespace mvp
