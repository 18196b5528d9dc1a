#pragma once
// A map point's wall label from the segmenter's per-frame labels at its projection (paper Sec. III-C):
// each observation passes the depth band, the gravity filter demotes a wall label when the point's
// viewing normal (mean viewing direction) is near vertical, i.e. the point is seen from above or below
// as floor and ceiling are (boundary bleed-through), and a saturating hysteresis counter decides the
// label, so it flips only under sustained contrary evidence. New points can be withheld (never wall)
// until they have enough labelled observations. Each part can be switched off for ablations.
#include <Eigen/Core>

#include "core/config/config.hpp"
#include "semantics/semantic_class.hpp"

namespace mvp {

struct PointLabelerParams {
  bool hysteresis = true;
  int saturation = 5;          // |counter| <= saturation
  int flip_margin = 2;         // the label turns wall at counter >= +margin, back at <= -margin
  bool gravity_filter = true;
  double max_view_elevation_deg = 50.0;  // viewing normal steeper than this above/below the horizon
  bool depth_band = true;
  double depth_min_m = 0.5;
  double depth_max_m = 8.0;
  // Off: on the replays' maps withholding cost recall without removing false walls (docs/parameters.md).
  bool withholding = false;
  int withhold_observations = 3;  // labelled observations before a point may be a wall point, when on
  // A point the SLAM fused into another passes its labels on (off: they are lost with its id, as before).
  bool carry_over_fused = true;

  static PointLabelerParams fromConfig(const ConfigNode& node);
};

// Per map point; a few bytes, kept beside the point.
struct PointLabelState {
  int counter = 0;           // wall evidence minus non-wall evidence, saturated
  int observations = 0;      // observations that passed the filters
  bool wall = false;         // the hysteresis output (or the last label without hysteresis)
};

class PointLabeler {
 public:
  explicit PointLabeler(const PointLabelerParams& params) : params_(params) {}

  // One labelled observation of a point at `point_w` from a camera at `camera_w` (world, z up);
  // `viewing_normal_w` is the point's mean viewing direction (unit, from the cameras to the point). Returns whether the
  // observation was used.
  bool observe(SemanticClass label, const Eigen::Vector3d& point_w, const Eigen::Vector3d& camera_w,
               const Eigen::Vector3d& viewing_normal_w, PointLabelState* state) const;
  bool isWall(const PointLabelState& state) const;
  // One point's state from two that turned out to be the same point (the SLAM fused them): the
  // evidence adds up (saturated); between the flip margins the kept point's label stays.
  PointLabelState merge(const PointLabelState& kept, const PointLabelState& merged) const;

  const PointLabelerParams& params() const { return params_; }

 private:
  // The label from the counter: wall from +flip_margin, non-wall from -flip_margin, unchanged between.
  void flip(PointLabelState* state) const;

  PointLabelerParams params_;
};

}  // namespace mvp
