#pragma once
// Parameters of the drift-aware association (paper Sec. III-C, Table "Key parameters"). Defaults are the
// paper's values; the ones the paper leaves open (score ceilings, the same-class competitor test, the
// start of the travelled length) are this project's choices, documented in docs/parameters.md.
#include "core/config/config.hpp"

namespace mvp {

struct AssociationParams {
  // Score s = w_angle * |dtheta| + w_distance * d~ + w_overlap * (1 - f).
  double w_angle = 6.0;      // 1/rad
  double w_distance = 1.0;   // 1/m
  double w_overlap = 1.0;
  // Gate: dd <= min(d0 + alpha * l, cap_class).
  double gate_d0_m = 1.0;
  double gate_alpha = 0.1;
  double cap_exterior_m = 5.0;
  double cap_interior_m = 2.5;
  double cap_column_m = 2.5;      // choice: columns are as densely packed as partitions
  // Saturated distance d~ = (1 - sigma) dd + sigma min(dd, d_sat), sigma ramping over [l_min, l_max].
  double d_sat_m = 1.0;
  double l_min_m = 15.0;
  double l_max_m = 40.0;
  // Rejection cascade.
  double runner_up_margin = 1.6;  // runner-up score must be >= margin * best score
  double ceiling_exterior = 1.5;  // choice: max accepted score per class
  double ceiling_interior = 1.2;
  double ceiling_column = 1.0;
  // choice: a same-class rival is at a comparable distance when dd_rival <= ratio * dd_best + slack.
  double competitor_distance_ratio = 2.0;
  double competitor_distance_m = 0.1;
  double competitor_angle_deg = 20.0;  // choice: ... and facing within this of the detected wall
  // choice: refuse a wall nearer to an opposed face up to this far behind the best one (the partition's
  // other side: the near face unbuilt); 0 = off.
  double max_partition_m = 0.0;
  // choice: a face the best one hides (more than hidden_face_depth_m behind it, facing within
  // competitor_angle_deg of it, within its extent) is no rival in the runner-up and competitor tests; true
  // restores it as one. Nearer than the depth, the two are a lining and its wall that as-built offsets and
  // fit noise mix up (the association check's three wrong matches without the depth were 0.09-0.10 m apart).
  bool hidden_faces_compete = false;
  double hidden_face_depth_m = 0.2;
  // Travelled length reset: accepted exterior matches with |n_i . n_j| >= this.
  double parallel_dot = 0.9;
  double initial_length_m = 0.0;  // choice: l starts at 0 at the initial pose (itself a reference)
  // choice: faces looking into a cavity narrower than this are no candidates (cavity_faces.hpp); 0 = all.
  double cavity_width_m = 0.2;

  // Reads the keys present under `node` (all optional, each range-checked); unknown keys are left for
  // Config::rejectUnusedKeys to report.
  static AssociationParams fromConfig(const ConfigNode& node);
};

}  // namespace mvp
