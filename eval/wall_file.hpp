#pragma once
// walls.json (a run's detected walls) and walls_gt.json (a dataset's as-built walls), the schema of
// docs/evaluation.md: {"walls": [{"id", "p0": [x, y], "p1": [x, y], "normal": [nx, ny], "state", "class",
// "observers", "plan_face": {"p0", "p1", "normal", "class"} | null}]}, plan frame, metres;
// walls_gt.json adds "visible"; a detected wall may give "reference_stamp_s", the cam0 stamp of the keyframe
// it was fitted at (and moved with). Keys the evaluation does not use ("observers", ...) are not read.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace mvp::eval {

struct WallFace {
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // unit; zero when the file gives none
  std::string face_class;                            // "exterior" | "interior" | "column" | ""
};

struct Wall {
  std::string id;  // as written (a number is kept as its decimal text)
  WallFace face;
  std::string state;  // "tentative" | "confirmed" | "rejected" (detected walls; only confirmed ones are detections)
  bool visible = false;  // ground-truth walls
  std::optional<WallFace> plan_face;
  std::optional<double> reference_stamp_s;  // detected walls: the stamp of the keyframe that fitted it
};

enum class WallFileKind {
  kDetected,     // "state" is required
  kGroundTruth,  // "visible" is required
};

// Throws mvp::Error(path, "key walls[i].p0", reason) on a missing or malformed entry: points that are not
// two finite numbers, a zero-length segment, an unknown state, a normal that is not of unit length.
std::vector<Wall> readWallFile(const std::string& path, WallFileKind kind);

}  // namespace mvp::eval
