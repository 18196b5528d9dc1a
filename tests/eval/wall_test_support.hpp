#pragma once
// Builders of walls and wall files for the wall-evaluation tests.
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/wall_file.hpp"

namespace mvp::eval::test {

inline WallFace face(Eigen::Vector2d p0, Eigen::Vector2d p1, Eigen::Vector2d normal, std::string face_class = "interior") {
  return {p0, p1, normal, std::move(face_class)};
}

inline Wall groundTruthWall(const WallFace& f, bool visible = true, std::optional<WallFace> plan = std::nullopt) {
  Wall wall;
  wall.face = f;
  wall.visible = visible;
  wall.plan_face = plan ? plan : std::optional<WallFace>(f);
  return wall;
}

inline Wall detectedWall(const WallFace& f, std::optional<WallFace> plan, std::string state = "confirmed") {
  Wall wall;
  wall.face = f;
  wall.state = std::move(state);
  wall.plan_face = std::move(plan);
  return wall;
}

inline nlohmann::json faceJson(const WallFace& f) {
  return {{"p0", {f.p0.x(), f.p0.y()}}, {"p1", {f.p1.x(), f.p1.y()}}, {"normal", {f.normal.x(), f.normal.y()}},
          {"class", f.face_class}};
}

// Writes walls.json (detected) or walls_gt.json (ground truth) in the contract's schema.
inline void writeWalls(const std::string& path, const std::vector<Wall>& walls, bool ground_truth) {
  nlohmann::json entries = nlohmann::json::array();
  for (std::size_t i = 0; i < walls.size(); ++i) {
    nlohmann::json entry = faceJson(walls[i].face);
    entry["id"] = static_cast<int>(i);
    entry["observers"] = {1, 2, 3};
    entry["plan_face"] = walls[i].plan_face ? faceJson(*walls[i].plan_face) : nlohmann::json(nullptr);
    if (walls[i].reference_stamp_s) entry["reference_stamp_s"] = *walls[i].reference_stamp_s;
    if (ground_truth) {
      entry["visible"] = walls[i].visible;
    } else {
      entry["state"] = walls[i].state;
    }
    entries.push_back(entry);
  }
  std::ofstream(path) << nlohmann::json{{"walls", entries}}.dump(1);
}

// `count` map points spread along a wall face, 3 cm off it, at heights 0.5..2.5 m.
inline std::vector<Eigen::Vector3d> pointsOn(const WallFace& f, int count) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const double s = (i + 0.5) / count;
    const Eigen::Vector2d p = f.p0 + s * (f.p1 - f.p0) + 0.03 * f.normal;
    points.emplace_back(p.x(), p.y(), 0.5 + 2.0 * s);
  }
  return points;
}

}  // namespace mvp::eval::test
