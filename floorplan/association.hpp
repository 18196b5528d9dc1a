#pragma once
// Drift-aware association of a detected wall W_s (in the plan frame through the current estimate) with
// its plan face W_plan (paper Sec. III-C): the gate dd <= min(d0 + alpha l, c_class), the drift-saturated
// distance, the score w_a |dtheta| + w_d d~ + w_f (1 - f), and the rejection cascade (class ceiling,
// runner-up margin, same-class competitor at a comparable perpendicular distance).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "floorplan/association_params.hpp"
#include "floorplan/wall_face.hpp"

namespace mvp {

struct DetectedWall {
  int id = 0;
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();  // plan frame (estimate)
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();  // towards the camera side
};

enum class AssociationOutcome {
  Accepted,
  NoCandidate,          // no face passed the gate
  AboveCeiling,         // best score above its class ceiling
  RunnerUpTooClose,     // runner-up score < margin x best
  SameClassCompetitor,  // a same-class face overlapping the wall at a comparable distance
  BehindOpposedFace,    // the wall lies nearer the far face of the best face's partition: the near one unbuilt
};
std::string toString(AssociationOutcome outcome);

struct AssociationCandidate {
  std::size_t face_index = 0;  // into the associator's face list
  double delta_theta = 0.0;    // |signed azimuth difference of the normals|, rad, in [0, pi]
  double delta_d = 0.0;        // perpendicular distance of the wall's midpoint to the face's line, m
  double delta_d_effective = 0.0;
  double overlap = 0.0;        // fraction of the detected extent within the face
  double score = 0.0;
};

struct AssociationResult {
  AssociationOutcome outcome = AssociationOutcome::NoCandidate;
  std::optional<std::size_t> face_index;  // set when accepted
  double travelled_length_m = 0.0;
  double gate_m = 0.0;                     // of the best candidate's class
  std::vector<AssociationCandidate> candidates;  // gated, best first
  bool accepted() const { return outcome == AssociationOutcome::Accepted; }
};

class WallAssociator {
 public:
  // Keeps the faces a camera can see (withoutCavityFaces with params.cavity_width_m) as its candidates.
  WallAssociator(AssociationParams params, const std::vector<WallFace>& faces);

  // Associates one wall given the travelled length l for its normal (DriftTracker::lengthSince).
  AssociationResult associate(const DetectedWall& wall, double travelled_length_m) const;

  // The pieces of the method, exposed for tests and tools.
  double gate(WallClass face_class, double travelled_length_m) const;
  double saturationBlend(double travelled_length_m) const;  // sigma in [0, 1]
  AssociationCandidate evaluate(const DetectedWall& wall, std::size_t face_index, double travelled_length_m) const;

  const std::vector<WallFace>& faces() const { return faces_; }
  const AssociationParams& params() const { return params_; }

 private:
  double ceiling(WallClass face_class) const;

  AssociationParams params_;
  std::vector<WallFace> faces_;
};

}  // namespace mvp
