#include "sim/site_furnishing.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace mvp::sim {
namespace {

constexpr double kCell_m = 0.05;  // coarse grid for distances to walls and to the path

// Distances (m) to the nearest wall and to the nearest path sample on a coarse grid over the raster.
class ClearanceMap {
 public:
  ClearanceMap(const FloorPlan& plan, const std::vector<Eigen::Vector2d>& path) : lo_(plan.rasterMin()) {
    const Eigen::Vector2d extent = plan.rasterMax() - lo_;
    cols_ = std::max(1, static_cast<int>(std::ceil(extent.x() / kCell_m)));
    rows_ = std::max(1, static_cast<int>(std::ceil(extent.y() / kCell_m)));
    cv::Mat walls;
    cv::resize(plan.walls, walls, cv::Size(cols_, rows_), 0, 0, cv::INTER_AREA);
    walls = walls > 0;
    cv::flip(walls, walls, 0);  // row 0 = lowest y from here on
    cv::distanceTransform(walls == 0, wall_distance_, cv::DIST_L2, 3);
    cv::Mat path_mask(rows_, cols_, CV_8UC1, cv::Scalar(255));
    for (const Eigen::Vector2d& p : path) {
      const cv::Point c = cell(p);
      if (c.x >= 0 && c.y >= 0 && c.x < cols_ && c.y < rows_) path_mask.at<unsigned char>(c) = 0;
    }
    cv::distanceTransform(path_mask, path_distance_, cv::DIST_L2, 3);
    inside_ = walls == 0;
    // Outside the building: free cells connected to the raster border.
    cv::Mat outside = inside_.clone();
    for (int x = 0; x < cols_; ++x) {
      for (const int y : {0, rows_ - 1}) {
        if (outside.at<unsigned char>(y, x) == 255) cv::floodFill(outside, cv::Point(x, y), cv::Scalar(128));
      }
    }
    for (int y = 0; y < rows_; ++y) {
      for (const int x : {0, cols_ - 1}) {
        if (outside.at<unsigned char>(y, x) == 255) cv::floodFill(outside, cv::Point(x, y), cv::Scalar(128));
      }
    }
    inside_ = outside == 255;
  }

  double toWall(const Eigen::Vector2d& p) const { return sample(wall_distance_, p); }
  double toPath(const Eigen::Vector2d& p) const { return sample(path_distance_, p); }
  bool inside(const Eigen::Vector2d& p) const {
    const cv::Point c = cell(p);
    return c.x >= 0 && c.y >= 0 && c.x < cols_ && c.y < rows_ && inside_.at<unsigned char>(c) != 0;
  }
  Eigen::Vector2d lo() const { return lo_; }
  Eigen::Vector2d hi() const { return lo_ + Eigen::Vector2d(cols_, rows_) * kCell_m; }

 private:
  cv::Point cell(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - lo_.x()) / kCell_m)), static_cast<int>(std::floor((p.y() - lo_.y()) / kCell_m))};
  }
  double sample(const cv::Mat& distance, const Eigen::Vector2d& p) const {
    const cv::Point c = cell(p);
    if (c.x < 0 || c.y < 0 || c.x >= cols_ || c.y >= rows_) return 0.0;
    return distance.at<float>(c) * kCell_m;
  }

  Eigen::Vector2d lo_;
  int cols_ = 1, rows_ = 1;
  cv::Mat wall_distance_, path_distance_, inside_;
};

TriangleTag tagOf(Surface surface, std::mt19937_64& rng) {
  TriangleTag tag;
  tag.surface = surface;
  tag.material = static_cast<std::uint32_t>(rng() & 0xffffffffu);
  return tag;
}

}  // namespace

FurnishingCounts furnishSite(const FloorPlan& as_built, const std::vector<Eigen::Vector2d>& camera_path,
                             const std::vector<DoorCut>& doors, const BuildingParams& building,
                             const AsBuiltParams& params, std::uint64_t seed, SiteModel* model) {
  FurnishingCounts counts;
  std::mt19937_64 rng(seed ^ 0xf0f1f2f3ULL);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double z0 = building.floor_z_m;
  const double z1 = z0 + building.ceiling_height_m;
  const ClearanceMap map(as_built, camera_path);

  // Lintels over the cut doors (wall material, the door opening below).
  for (const DoorCut& door : doors) {
    TriangleTag tag;
    tag.surface = Surface::Wall;
    tag.material = 1;
    const double h = 0.5 * (z1 - (z0 + building.door_height_m));
    model->addBox({door.centre.x(), door.centre.y(), z1 - h}, {std::max(door.half_depth, 0.03), door.half_width, h},
                  std::atan2(door.axis.y(), door.axis.x()), tag);
  }

  // Strip lights on the lamp grid of the appearance model, where the ceiling is over the building.
  const Eigen::Vector2d lo = map.lo();
  const Eigen::Vector2d hi = map.hi();
  for (double x = std::ceil(lo.x() / 3.6) * 3.6; x < hi.x(); x += 3.6) {
    for (double y = std::ceil(lo.y() / 2.4) * 2.4; y < hi.y(); y += 2.4) {
      const Eigen::Vector2d p(x, y);
      if (!map.inside(p) || map.toWall(p) < 0.4) continue;
      model->addBox({x, y, z1 - 0.06}, {0.6, 0.07, 0.03}, 0.0, tagOf(Surface::Lamp, rng));
      ++counts.lamps;
    }
  }

  // Count objects by the building's free area.
  double free_area = 0;
  for (double x = lo.x(); x < hi.x(); x += 0.5) {
    for (double y = lo.y(); y < hi.y(); y += 0.5) free_area += map.inside({x, y}) && map.toWall({x, y}) > 0 ? 0.25 : 0.0;
  }
  const auto count = [&](double per_100m2) { return static_cast<int>(std::lround(per_100m2 * free_area / 100.0)); };
  // A random free point satisfying the clearances; false after many misses.
  const auto place = [&](double min_wall, double max_wall, double path_clearance, Eigen::Vector2d* out) {
    for (int attempt = 0; attempt < 400; ++attempt) {
      const Eigen::Vector2d p(lo.x() + uniform(rng) * (hi.x() - lo.x()), lo.y() + uniform(rng) * (hi.y() - lo.y()));
      if (!map.inside(p)) continue;
      const double wall = map.toWall(p);
      if (wall < min_wall || wall > max_wall || map.toPath(p) < path_clearance) continue;
      *out = p;
      return true;
    }
    return false;
  };

  // Pipes and ducts: long straight runs under the ceiling (the camera never reaches that height).
  for (int i = 0; i < count(params.pipes_per_100m2); ++i) {
    Eigen::Vector2d p;
    if (!place(0.2, 3.0, 0.0, &p)) break;
    const bool along_x = uniform(rng) < 0.5;
    const double length = 4.0 + 8.0 * uniform(rng);
    const double radius = 0.04 + 0.12 * uniform(rng);
    model->addBox({p.x(), p.y(), z1 - 0.15 - radius - 0.3 * uniform(rng)}, {0.5 * length, radius, radius},
                  along_x ? 0.0 : M_PI / 2, tagOf(Surface::Pipe, rng));
    ++counts.pipes;
  }
  // Material stacks, pallets, boxes: near walls mostly.
  for (int i = 0; i < count(params.clutter_per_100m2); ++i) {
    Eigen::Vector2d p;
    if (!place(0.5, 2.5, params.path_clearance_m + 0.6, &p)) break;
    const double yaw = uniform(rng) < 0.7 ? 0.0 : uniform(rng) * M_PI;
    const int stack = 1 + static_cast<int>(uniform(rng) * 3);
    double z = z0;
    const Eigen::Vector3d half(0.3 + 0.5 * uniform(rng), 0.2 + 0.4 * uniform(rng), 0.0);
    for (int k = 0; k < stack; ++k) {
      const double h = 0.1 + 0.4 * uniform(rng);
      model->addBox({p.x() + 0.05 * (uniform(rng) - 0.5), p.y() + 0.05 * (uniform(rng) - 0.5), z + 0.5 * h},
                    {half.x() * (1.0 - 0.1 * k), half.y() * (1.0 - 0.1 * k), 0.5 * h}, yaw, tagOf(Surface::Clutter, rng));
      z += h;
    }
    ++counts.clutter;
  }
  // Shoring props: clusters of thin steel posts floor to ceiling on a ~1.2 m grid.
  for (int i = 0; i < count(params.props_per_100m2); ++i) {
    Eigen::Vector2d p;
    if (!place(0.4, 6.0, params.path_clearance_m + 1.3, &p)) break;
    const int nx = 2 + static_cast<int>(uniform(rng) * 3);
    const int ny = 1 + static_cast<int>(uniform(rng) * 3);
    for (int a = 0; a < nx; ++a) {
      for (int b = 0; b < ny; ++b) {
        const Eigen::Vector2d q = p + Eigen::Vector2d(a * 1.2, b * 1.2) + 0.1 * Eigen::Vector2d(uniform(rng), uniform(rng));
        if (!map.inside(q) || map.toWall(q) < 0.1 || map.toPath(q) < params.path_clearance_m) continue;
        model->addBox({q.x(), q.y(), 0.5 * (z0 + z1)}, {0.03, 0.03, 0.5 * (z1 - z0)}, 0.0, tagOf(Surface::Prop, rng));
      }
    }
    ++counts.props;
  }
  // Scaffold frames in front of walls: two posts, rails every 0.5 m.
  for (int i = 0; i < count(params.scaffolds_per_100m2); ++i) {
    Eigen::Vector2d p;
    if (!place(0.35, 0.8, params.path_clearance_m + 0.8, &p)) break;
    const double yaw = uniform(rng) < 0.5 ? 0.0 : M_PI / 2;
    const Eigen::Vector2d axis(std::cos(yaw), std::sin(yaw));
    const double half = 1.0;
    const double height = std::min(2.0, z1 - z0 - 0.3);
    const TriangleTag tag = tagOf(Surface::Scaffold, rng);
    for (const double s : {-half, half}) {
      const Eigen::Vector2d q = p + s * axis;
      model->addBox({q.x(), q.y(), z0 + 0.5 * height}, {0.025, 0.025, 0.5 * height}, yaw, tag);
    }
    for (double z = z0 + 0.5; z <= z0 + height; z += 0.5) {
      model->addBox({p.x(), p.y(), z}, {half, 0.02, 0.02}, yaw, tag);
    }
    ++counts.scaffolds;
  }
  return counts;
}

}  // namespace mvp::sim
