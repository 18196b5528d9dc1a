#include "semantics/walls_json.hpp"

#include "core/io/json_file.hpp"

namespace mvp {

nlohmann::json wallsJson(const std::vector<TrackedWall>& walls, const std::map<int, WallMatchMessage>& matches,
                         const std::map<std::uint64_t, double>& keyframe_stamps_s) {
  nlohmann::json out = nlohmann::json::array();
  for (const TrackedWall& wall : walls) {
    nlohmann::json observers = nlohmann::json::array();
    for (const WallMeasurement& m : wall.measurements) observers.push_back(m.keyframe);
    const Eigen::Vector3d n = wall.plane.normal();
    nlohmann::json plan_face = nullptr;
    if (const auto match = matches.find(wall.id); match != matches.end()) {
      const WallMatchMessage& m = match->second;
      plan_face = {{"p0", {m.p0.x(), m.p0.y()}},
                   {"p1", {m.p1.x(), m.p1.y()}},
                   {"normal", {m.normal.x(), m.normal.y()}},
                   {"class", m.wall_class}};
    }
    nlohmann::json entry = {{"id", wall.id},
                   {"p0", {wall.p0.x(), wall.p0.y()}},
                   {"p1", {wall.p1.x(), wall.p1.y()}},
                   {"normal", {n.x(), n.y()}},
                   {"state", toString(wall.state)},
                   {"observers", observers},
                   {"best_inliers", wall.best_inliers},
                   {"plan_face", plan_face}};
    if (!wall.stretches.empty()) entry["stretches"] = wall.stretches;
    if (!wall.measurements.empty()) {
      const std::uint64_t reference = bestMeasurement(wall).keyframe;
      entry["reference_keyframe"] = reference;
      if (const auto stamp = keyframe_stamps_s.find(reference); stamp != keyframe_stamps_s.end()) {
        entry["reference_stamp_s"] = stamp->second;
      }
    }
    out.push_back(std::move(entry));
  }
  return {{"walls", out}};
}

void writeWallsJson(const std::string& path, const std::vector<TrackedWall>& walls,
                    const std::map<int, WallMatchMessage>& matches,
                    const std::map<std::uint64_t, double>& keyframe_stamps_s) {
  writeJsonFile(path, wallsJson(walls, matches, keyframe_stamps_s));
}

}  // namespace mvp
