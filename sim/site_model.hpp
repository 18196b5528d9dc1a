#pragma once
// The synthetic site as triangles, each tagged with what it is (for appearance and semantic labels) and,
// for walls, which straight boundary run of the as-built plan it belongs to (for visibility flags).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace mvp::sim {

enum class Surface : std::uint8_t { Wall, Floor, Ceiling, Column, Clutter, Prop, Scaffold, Pipe, Lamp };

struct TriangleTag {
  Surface surface = Surface::Wall;
  std::uint32_t material = 0;   // seeds the texture variant
  std::int32_t wall_run = -1;   // index into SiteModel::wall_runs, or -1
};

// A straight vertical wall piece extruded from one edge of a plan contour.
struct WallRun {
  Eigen::Vector2d p0, p1;       // plan metres
  Eigen::Vector2d normal;       // into the free side
};

struct SiteModel {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<TriangleTag> tags;
  std::vector<WallRun> wall_runs;
  double floor_z = 0.0;
  double ceiling_z = 3.0;

  void addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
               const TriangleTag& tag);
  // A box of half-extents `half` (x, y in its own yawed frame, z up) centred at `centre`.
  void addBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw, const TriangleTag& tag);
};

}  // namespace mvp::sim
