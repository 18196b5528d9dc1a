#include "semantics/wall_crossing.hpp"

#include <cmath>

namespace mvp {

WallCrossingParams WallCrossingParams::fromConfig(const ConfigNode& node) {
  WallCrossingParams p;
  p.enabled = node.get<bool>("enabled", p.enabled);
  p.end_margin_m = node.getInRange<double>("end_margin_m", p.end_margin_m, 0.0, 100.0);
  p.min_angle_deg = node.getInRange<double>("min_angle_deg", p.min_angle_deg, 0.0, 90.0);
  return p;
}

bool segmentsCross(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                   const Eigen::Vector2d& b1, const WallCrossingParams& params) {
  const Eigen::Vector2d da = a1 - a0, db = b1 - b0;
  const double la = da.norm(), lb = db.norm();
  if (la <= 2.0 * params.end_margin_m || lb <= 2.0 * params.end_margin_m) return false;
  const double cross = da.x() * db.y() - da.y() * db.x();
  if (std::abs(cross) <= la * lb * std::sin(params.min_angle_deg * M_PI / 180.0)) return false;
  // a0 + s da = b0 + t db
  const Eigen::Vector2d w = b0 - a0;
  const double s = (w.x() * db.y() - w.y() * db.x()) / cross;
  const double t = (w.x() * da.y() - w.y() * da.x()) / cross;
  const double ma = params.end_margin_m / la, mb = params.end_margin_m / lb;
  return s > ma && s < 1.0 - ma && t > mb && t < 1.0 - mb;
}

}  // namespace mvp
