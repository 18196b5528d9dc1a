#include "semantics/walls_json.hpp"

#include "core/io/json_file.hpp"

namespace mvp {

nlohmann::json wallsJson(const std::vector<TrackedWall>& walls) {
  nlohmann::json out = nlohmann::json::array();
  for (const TrackedWall& wall : walls) {
    nlohmann::json observers = nlohmann::json::array();
    for (const WallMeasurement& m : wall.measurements) observers.push_back(m.keyframe);
    const Eigen::Vector3d n = wall.plane.normal();
    out.push_back({{"id", wall.id},
                   {"p0", {wall.p0.x(), wall.p0.y()}},
                   {"p1", {wall.p1.x(), wall.p1.y()}},
                   {"normal", {n.x(), n.y()}},
                   {"state", toString(wall.state)},
                   {"observers", observers},
                   {"best_inliers", wall.best_inliers},
                   {"plan_face", nullptr}});
  }
  return {{"walls", out}};
}

void writeWallsJson(const std::string& path, const std::vector<TrackedWall>& walls) {
  writeJsonFile(path, wallsJson(walls));
}

}  // namespace mvp
