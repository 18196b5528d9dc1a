#pragma once
// The association's check on a sequence: a trajectory replayed through a plan, the plan faces a 360-degree
// camera sees within the depth band taken as the "detected walls" (2D ray casting on the wall raster),
// perturbed by as-built deviations, wall-fit noise and a random-walk drift of about 1% of the distance
// travelled, then associated one by one as they are confirmed. An accepted match corrects the drift along
// its face normal, as the integration stage would. Until the simulator's walls_gt.json exists, the
// detected walls are derived from the plan itself (see docs/floorplan.md).
#include <cstdint>
#include <vector>

#include "floorplan/association.hpp"
#include "floorplan/floor_plan.hpp"

namespace mvp {

struct TrajectorySample {
  double t = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // plan frame, ground truth
};

struct SequenceCheckOptions {
  double keyframe_spacing_m = 0.3;
  double depth_min_m = 0.5;  // depth band of wall labels
  double depth_max_m = 6.0;
  int rays = 720;
  int min_observations = 5;         // keyframes seeing a face before it is a confirmed wall
  double min_visible_extent_m = 1.0;
  double drift_fraction = 0.01;     // drift grows ~ this x distance travelled
  double drift_heading_walk_rad = 0.3;  // per keyframe: how quickly the drift direction wanders
  double yaw_drift_deg_per_sqrt_m = 0.1;
  double asbuilt_offset_sigma_m = 0.03;  // as-built wall vs plan, along the normal
  double asbuilt_yaw_sigma_deg = 0.3;
  double fit_offset_sigma_m = 0.02;      // wall-fit noise
  double fit_yaw_sigma_deg = 1.0;
  bool correct_on_accept = true;
  std::uint32_t seed = 1;
};

struct SequenceCheckResult {
  int detected = 0;   // confirmed walls handed to the association
  int accepted = 0;
  int correct = 0;    // accepted and matched to the face (or a geometrically equal one) they realize
  int no_candidate = 0, above_ceiling = 0, runner_up = 0, competitor = 0;
  double travelled_m = 0.0;
  double max_drift_m = 0.0;
  double precision() const { return accepted ? static_cast<double>(correct) / accepted : 1.0; }
  double recall() const { return detected ? static_cast<double>(correct) / detected : 0.0; }
  void add(const SequenceCheckResult& other);
};

SequenceCheckResult runAssociationSequenceCheck(const FloorPlan& plan, const std::vector<TrajectorySample>& trajectory,
                                                const AssociationParams& params, const SequenceCheckOptions& options);

}  // namespace mvp
