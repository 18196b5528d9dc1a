#include "sim/plan_extrusion.hpp"

#include <opencv2/imgproc.hpp>

#include "sim/procedural_noise.hpp"

namespace mvp::sim {
namespace {

constexpr double kMaxColumnSize_m = 1.3;

bool isFree(const FloorPlan& plan, const Eigen::Vector2d& p) {
  const auto px = plan.pixelAt(p);
  return px && plan.walls.at<unsigned char>(*px) == 0;
}

}  // namespace

void extrudePlanWalls(const FloorPlan& plan, double floor_z, double ceiling_z, std::uint64_t seed, SiteModel* model,
                      double tolerance_m) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(plan.walls.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
  const double r = plan.resolution_m;
  for (std::size_t c = 0; c < contours.size(); ++c) {
    std::vector<cv::Point> polygon;
    cv::approxPolyDP(contours[c], polygon, tolerance_m / r, true);
    if (polygon.size() < 2) continue;
    const cv::Rect box = cv::boundingRect(contours[c]);
    const bool column = box.width * r < kMaxColumnSize_m && box.height * r < kMaxColumnSize_m;
    TriangleTag tag;
    tag.surface = column ? Surface::Column : Surface::Wall;
    // One material per contour: a wall network is poured or built of one kind, columns are concrete.
    tag.material = static_cast<std::uint32_t>(hash3(seed, static_cast<std::int64_t>(c), 17, 0) & 0xffffffffu);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const cv::Point& a = polygon[i];
      const cv::Point& b = polygon[(i + 1) % polygon.size()];
      const Eigen::Vector2d p0 = plan.pixelToPlan(a.x, a.y);
      const Eigen::Vector2d p1 = plan.pixelToPlan(b.x, b.y);
      const double length = (p1 - p0).norm();
      if (length < 0.5 * r) continue;
      const Eigen::Vector2d direction = (p1 - p0) / length;
      Eigen::Vector2d normal(-direction.y(), direction.x());
      const Eigen::Vector2d mid = 0.5 * (p0 + p1);
      // Contours run through boundary pixel centres; the free side is a couple of pixels off the line.
      if (!isFree(plan, mid + 2.0 * r * normal) && isFree(plan, mid - 2.0 * r * normal)) normal = -normal;
      // The visible surface is the outer edge of the boundary pixels, half a pixel towards free space.
      const Eigen::Vector2d q0 = p0 + 0.5 * r * normal;
      const Eigen::Vector2d q1 = p1 + 0.5 * r * normal;
      tag.wall_run = column ? -1 : static_cast<std::int32_t>(model->wall_runs.size());
      if (!column) model->wall_runs.push_back({q0, q1, normal});
      model->addQuad({q0.x(), q0.y(), floor_z}, {q1.x(), q1.y(), floor_z}, {q1.x(), q1.y(), ceiling_z},
                     {q0.x(), q0.y(), ceiling_z}, tag);
    }
  }
}

void addFloorAndCeiling(const FloorPlan& plan, double floor_z, double ceiling_z, SiteModel* model) {
  const Eigen::Vector2d lo = plan.rasterMin();
  const Eigen::Vector2d hi = plan.rasterMax();
  TriangleTag floor_tag;
  floor_tag.surface = Surface::Floor;
  TriangleTag ceiling_tag;
  ceiling_tag.surface = Surface::Ceiling;
  model->addQuad({lo.x(), lo.y(), floor_z}, {hi.x(), lo.y(), floor_z}, {hi.x(), hi.y(), floor_z},
                 {lo.x(), hi.y(), floor_z}, floor_tag);
  model->addQuad({lo.x(), lo.y(), ceiling_z}, {lo.x(), hi.y(), ceiling_z}, {hi.x(), hi.y(), ceiling_z},
                 {hi.x(), lo.y(), ceiling_z}, ceiling_tag);
  model->floor_z = floor_z;
  model->ceiling_z = ceiling_z;
}

}  // namespace mvp::sim
