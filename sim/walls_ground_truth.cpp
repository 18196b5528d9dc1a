#include "sim/walls_ground_truth.hpp"

#include <algorithm>
#include <cmath>

#include "core/median.hpp"

namespace mvp::sim {
namespace {

constexpr double kSearch_m = 0.2;        // as-built walls are searched this far on both sides of the face
constexpr double kSampleStep_m = 0.1;
constexpr double kBuiltFraction = 0.6;   // a face is built when this fraction of its samples finds a wall
constexpr double kRunDistance_m = 0.06;  // a rendered wall run lies on the face within this distance

nlohmann::json point(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

// Offset along the normal of the as-built surface at plan point p (negative = behind the planned face).
bool surfaceOffset(const FloorPlan& as_built, const Eigen::Vector2d& p, const Eigen::Vector2d& n, double* offset) {
  const double step = as_built.resolution_m;
  for (double d = kSearch_m; d >= -kSearch_m; d -= step) {
    const Eigen::Vector2d q = p + d * n;
    if (as_built.isWall(q.x(), q.y())) {
      *offset = d;
      return true;
    }
  }
  return false;
}

}  // namespace

nlohmann::json wallsGroundTruth(const FloorPlan& planned, const FloorPlan& as_built, const SiteModel& model,
                                const WallVisibility& visibility) {
  nlohmann::json walls = nlohmann::json::array();
  for (const WallFace& face : planned.faces) {
    const Eigen::Vector2d dir = face.direction();
    std::vector<double> offsets;
    int samples = 0;
    for (double s = 0.05; s <= face.length() - 0.05; s += kSampleStep_m) {
      ++samples;
      double offset = 0;
      if (surfaceOffset(as_built, face.p0 + s * dir, face.normal, &offset)) offsets.push_back(offset);
    }
    if (samples == 0 || static_cast<double>(offsets.size()) < kBuiltFraction * samples) continue;  // not built
    const double offset = upperMedian(std::move(offsets));
    const Eigen::Vector2d p0 = face.p0 + offset * face.normal;
    const Eigen::Vector2d p1 = face.p1 + offset * face.normal;

    // Seen: the most-seen rendered run lying on this segment, facing the same way.
    int frames = 0;
    for (std::size_t r = 0; r < model.wall_runs.size() && r < visibility.frames_seen.size(); ++r) {
      const WallRun& run = model.wall_runs[r];
      if (run.normal.dot(face.normal) < 0.95) continue;
      const Eigen::Vector2d mid = 0.5 * (run.p0 + run.p1);
      if (std::abs(face.normal.dot(mid - p0)) > kRunDistance_m) continue;
      const double along = dir.dot(mid - p0);
      if (along < 0 || along > face.length()) continue;
      frames = std::max(frames, visibility.frames_seen[r]);
    }
    const std::string wall_class = toString(face.wall_class);
    walls.push_back({{"id", face.id},
                     {"p0", point(p0)},
                     {"p1", point(p1)},
                     {"normal", point(face.normal)},
                     {"state", "confirmed"},
                     {"class", wall_class},
                     {"observers", nlohmann::json::array()},
                     {"plan_face", {{"p0", point(face.p0)}, {"p1", point(face.p1)}, {"normal", point(face.normal)},
                                    {"class", wall_class}}},
                     {"offset_m", offset},
                     {"frames_seen", frames},
                     {"visible", frames >= visibility.min_frames}});
  }
  return {{"frame", "plan"}, {"walls", walls}};
}

}  // namespace mvp::sim
