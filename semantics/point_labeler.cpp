#include "semantics/point_labeler.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {

PointLabelerParams PointLabelerParams::fromConfig(const ConfigNode& node) {
  PointLabelerParams p;
  p.hysteresis = node.get<bool>("hysteresis", p.hysteresis);
  p.saturation = node.getInRange<int>("saturation", p.saturation, 1, 1000);
  p.flip_margin = node.getInRange<int>("flip_margin", p.flip_margin, 1, p.saturation);
  p.gravity_filter = node.get<bool>("gravity_filter", p.gravity_filter);
  p.max_view_elevation_deg = node.getInRange<double>("max_view_elevation_deg", p.max_view_elevation_deg, 0.0, 90.0);
  p.depth_band = node.get<bool>("depth_band", p.depth_band);
  p.depth_min_m = node.getInRange<double>("depth_min_m", p.depth_min_m, 0.0, 1000.0);
  p.depth_max_m = node.getInRange<double>("depth_max_m", p.depth_max_m, p.depth_min_m, 1000.0);
  p.withholding = node.get<bool>("withholding", p.withholding);
  p.withhold_observations = node.getInRange<int>("withhold_observations", p.withhold_observations, 0, 1000);
  p.carry_over_fused = node.get<bool>("carry_over_fused", p.carry_over_fused);
  return p;
}

PointLabelState PointLabeler::merge(const PointLabelState& kept, const PointLabelState& merged) const {
  PointLabelState joined = kept;
  joined.observations = kept.observations + merged.observations;
  joined.counter = std::clamp(kept.counter + merged.counter, -params_.saturation, params_.saturation);
  if (params_.hysteresis) flip(&joined);
  return joined;
}

void PointLabeler::flip(PointLabelState* state) const {
  if (state->counter >= params_.flip_margin) state->wall = true;
  if (state->counter <= -params_.flip_margin) state->wall = false;
}

bool PointLabeler::observe(SemanticClass label, const Eigen::Vector3d& point_w, const Eigen::Vector3d& camera_w,
                           const Eigen::Vector3d& viewing_normal_w, PointLabelState* state) const {
  if (label == SemanticClass::Unknown) return false;
  if (params_.depth_band) {
    const double depth = (point_w - camera_w).norm();
    if (depth < params_.depth_min_m || depth > params_.depth_max_m) return false;
  }
  bool wall = label == SemanticClass::Wall;
  if (wall && params_.gravity_filter) {
    const double elevation = std::asin(std::clamp(std::abs(viewing_normal_w.z()), 0.0, 1.0)) * 180.0 / M_PI;
    if (elevation > params_.max_view_elevation_deg) wall = false;
  }
  ++state->observations;
  if (!params_.hysteresis) {
    state->wall = wall;
    return true;
  }
  state->counter = std::clamp(state->counter + (wall ? 1 : -1), -params_.saturation, params_.saturation);
  flip(state);
  return true;
}

bool PointLabeler::isWall(const PointLabelState& state) const {
  if (params_.withholding && state.observations < params_.withhold_observations) return false;
  return state.wall;
}

}  // namespace mvp
