#include "floorplan/geojson.hpp"

namespace mvp {
namespace {

nlohmann::json position(const Georeference& geo, const Eigen::Vector3d& p) {
  const GeoPoint g = planToGeographic(geo, p);
  return nlohmann::json::array({g.longitude_deg, g.latitude_deg, g.height_m});  // GeoJSON order: lon, lat
}

nlohmann::json collection(nlohmann::json features) {
  return {{"type", "FeatureCollection"}, {"features", std::move(features)}};
}

}  // namespace

nlohmann::json facesToGeoJson(const std::vector<WallFace>& faces, const Georeference& geo) {
  nlohmann::json features = nlohmann::json::array();
  for (const auto& f : faces) {
    features.push_back({{"type", "Feature"},
                        {"geometry",
                         {{"type", "LineString"},
                          {"coordinates", {position(geo, {f.p0.x(), f.p0.y(), 0.0}), position(geo, {f.p1.x(), f.p1.y(), 0.0})}}}},
                        {"properties", {{"id", f.id}, {"class", toString(f.wall_class)}}}});
  }
  return collection(std::move(features));
}

nlohmann::json trajectoryToGeoJson(const std::vector<TrajectoryPoint>& trajectory, const Georeference& geo) {
  nlohmann::json coordinates = nlohmann::json::array();
  for (const auto& point : trajectory) coordinates.push_back(position(geo, point.p_plan));
  nlohmann::json properties = nlohmann::json::object();
  if (!trajectory.empty()) {
    properties["t_start"] = trajectory.front().t;
    properties["t_end"] = trajectory.back().t;
  }
  nlohmann::json features = nlohmann::json::array();
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coordinates)}}},
                      {"properties", std::move(properties)}});
  return collection(std::move(features));
}

}  // namespace mvp
