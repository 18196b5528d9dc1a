#pragma once
// GeoJSON (RFC 7946: WGS84 longitude/latitude) of plan-frame content through a plan georeference.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "floorplan/georeference.hpp"
#include "floorplan/wall_face.hpp"

namespace mvp {

struct TrajectoryPoint {
  double t = 0.0;
  Eigen::Vector3d p_plan = Eigen::Vector3d::Zero();
};

// A FeatureCollection with one LineString per face (properties: id, class).
nlohmann::json facesToGeoJson(const std::vector<WallFace>& faces, const Georeference& geo);
// A FeatureCollection with the trajectory as one LineString (properties: start/end time).
nlohmann::json trajectoryToGeoJson(const std::vector<TrajectoryPoint>& trajectory, const Georeference& geo);

}  // namespace mvp
