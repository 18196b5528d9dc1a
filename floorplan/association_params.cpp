#include "floorplan/association_params.hpp"

namespace mvp {

AssociationParams AssociationParams::fromConfig(const ConfigNode& node) {
  AssociationParams p;
  constexpr double kBig = 1e6;
  p.w_angle = node.getInRange("w_angle", p.w_angle, 0.0, kBig);
  p.w_distance = node.getInRange("w_distance", p.w_distance, 0.0, kBig);
  p.w_overlap = node.getInRange("w_overlap", p.w_overlap, 0.0, kBig);
  p.gate_d0_m = node.getInRange("gate_d0_m", p.gate_d0_m, 0.0, kBig);
  p.gate_alpha = node.getInRange("gate_alpha", p.gate_alpha, 0.0, 10.0);
  p.cap_exterior_m = node.getInRange("cap_exterior_m", p.cap_exterior_m, 0.0, kBig);
  p.cap_interior_m = node.getInRange("cap_interior_m", p.cap_interior_m, 0.0, kBig);
  p.cap_column_m = node.getInRange("cap_column_m", p.cap_column_m, 0.0, kBig);
  p.d_sat_m = node.getInRange("d_sat_m", p.d_sat_m, 0.0, kBig);
  p.l_min_m = node.getInRange("l_min_m", p.l_min_m, 0.0, kBig);
  p.l_max_m = node.getInRange("l_max_m", p.l_max_m, 0.0, kBig);
  if (p.l_max_m < p.l_min_m) node.fail("l_max_m", "must not be smaller than l_min_m");
  p.runner_up_margin = node.getInRange("runner_up_margin", p.runner_up_margin, 1.0, 100.0);
  p.ceiling_exterior = node.getInRange("ceiling_exterior", p.ceiling_exterior, 0.0, kBig);
  p.ceiling_interior = node.getInRange("ceiling_interior", p.ceiling_interior, 0.0, kBig);
  p.ceiling_column = node.getInRange("ceiling_column", p.ceiling_column, 0.0, kBig);
  p.competitor_distance_ratio = node.getInRange("competitor_distance_ratio", p.competitor_distance_ratio, 0.0, kBig);
  p.competitor_distance_m = node.getInRange("competitor_distance_m", p.competitor_distance_m, 0.0, kBig);
  p.competitor_angle_deg = node.getInRange("competitor_angle_deg", p.competitor_angle_deg, 0.0, 180.0);
  p.max_partition_m = node.getInRange("max_partition_m", p.max_partition_m, 0.0, 10.0);
  p.hidden_faces_compete = node.get<bool>("hidden_faces_compete", p.hidden_faces_compete);
  p.hidden_face_depth_m = node.getInRange("hidden_face_depth_m", p.hidden_face_depth_m, 0.0, 10.0);
  p.parallel_dot = node.getInRange("parallel_dot", p.parallel_dot, 0.0, 1.0);
  p.initial_length_m = node.getInRange("initial_length_m", p.initial_length_m, 0.0, kBig);
  p.cavity_width_m = node.getInRange("cavity_width_m", p.cavity_width_m, 0.0, 10.0);
  return p;
}

}  // namespace mvp
