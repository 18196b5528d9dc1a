#pragma once
// The association's check on a sequence: a trajectory replayed through a plan, the plan faces a 360-degree
// camera sees within the depth band taken as the "detected walls" (2D ray casting on the wall raster),
// perturbed by as-built deviations, wall-fit noise and a random-walk drift of about 1% of the distance
// travelled, then associated one by one as they are confirmed. An accepted match corrects the drift along
// its face normal, as the integration stage would. The walls the camera sees are either the plan's own
// faces with drawn as-built deviations, or the as-built walls of a simulated site (its walls_gt.json:
// unbuilt walls missing, real offsets, door cuts), each knowing the plan face it realizes.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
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
  int no_candidate = 0, above_ceiling = 0, runner_up = 0, competitor = 0, behind_opposed = 0;
  double travelled_m = 0.0;
  double max_drift_m = 0.0;
  double precision() const { return accepted ? static_cast<double>(correct) / accepted : 1.0; }
  double recall() const { return detected ? static_cast<double>(correct) / detected : 0.0; }
  void add(const SequenceCheckResult& other);
};

// A wall of the site the camera moves through: its surface and the plan face it realizes.
struct SiteWall {
  WallFace surface;        // plan frame
  std::size_t plan_face;   // index into the plan's faces
};

struct SequenceSite {
  const FloorPlan* raster = nullptr;  // what the rays hit (non-zero pixels are walls); must outlive the check
  std::vector<SiteWall> walls;
  // Plan-derived walls are the plan's faces exactly, so the options' as-built deviations are drawn for
  // them; a simulated site's walls already are as built.
  bool draw_asbuilt_deviations = false;
};

// The plan's faces as the site: every face built exactly where planned (plus the drawn deviations).
SequenceSite planDerivedSite(const FloorPlan& plan);

// A simulated site from its as-built raster and walls_gt.json ({"walls": [{"id", "p0", "p1", "normal", ...}]},
// ids being the plan's face ids). Throws mvp::Error(source, ...) on an id the plan does not have.
SequenceSite simulatedSite(const FloorPlan& plan, const FloorPlan& as_built, const nlohmann::json& walls_gt,
                           const std::string& source);

SequenceCheckResult runAssociationSequenceCheck(const FloorPlan& plan, const SequenceSite& site,
                                                const std::vector<TrajectorySample>& trajectory,
                                                const AssociationParams& params, const SequenceCheckOptions& options);

}  // namespace mvp
