#include "floorplan/association.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/pose4dof.hpp"
#include "floorplan/cavity_faces.hpp"

namespace mvp {
namespace {

// Whether `front` hides `face` from every viewpoint on its free side: `face` faces the same way (normals
// within `max_angle_rad`, the competitor test's angle), lies wholly more than `depth_m` behind it and
// within its extent. While `front` stands, a camera cannot have seen `face`, so `face` is no rival for a
// wall on `front` (on floor_4 a lining 0.4 m behind the core's shaft wall, 2.0 x the wall's 0.12 m + 0.1 m
// away, refused the shaft wall to the wall the rig fitted on it all run; with the start 0.4 m off along x
// that error stayed to the end).
bool hiddenBehind(const WallFace& face, const WallFace& front, double depth_m, double max_angle_rad) {
  constexpr double kExtentTolerance_m = 0.1;
  if (face.normal.dot(front.normal) < std::cos(max_angle_rad)) return false;
  const Eigen::Vector2d along = front.direction();
  for (const Eigen::Vector2d& end : {face.p0, face.p1}) {
    const double s = along.dot(end - front.p0);
    if (front.signedDistance(end) > -depth_m || s < -kExtentTolerance_m || s > front.length() + kExtentTolerance_m) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::string toString(AssociationOutcome outcome) {
  switch (outcome) {
    case AssociationOutcome::Accepted: return "accepted";
    case AssociationOutcome::NoCandidate: return "no_candidate";
    case AssociationOutcome::AboveCeiling: return "above_ceiling";
    case AssociationOutcome::RunnerUpTooClose: return "runner_up_too_close";
    case AssociationOutcome::SameClassCompetitor: return "same_class_competitor";
    case AssociationOutcome::BehindOpposedFace: return "behind_opposed_face";
  }
  return "unknown";
}

WallAssociator::WallAssociator(AssociationParams params, const std::vector<WallFace>& faces)
    : params_(params), faces_(withoutCavityFaces(faces, params.cavity_width_m)) {}

double WallAssociator::gate(WallClass face_class, double travelled_length_m) const {
  const double cap = face_class == WallClass::Exterior   ? params_.cap_exterior_m
                     : face_class == WallClass::Interior ? params_.cap_interior_m
                                                         : params_.cap_column_m;
  return std::min(params_.gate_d0_m + params_.gate_alpha * travelled_length_m, cap);
}

double WallAssociator::ceiling(WallClass face_class) const {
  return face_class == WallClass::Exterior   ? params_.ceiling_exterior
         : face_class == WallClass::Interior ? params_.ceiling_interior
                                             : params_.ceiling_column;
}

double WallAssociator::saturationBlend(double l) const {
  if (l <= params_.l_min_m) return 0.0;
  if (l >= params_.l_max_m) return 1.0;
  return (l - params_.l_min_m) / (params_.l_max_m - params_.l_min_m);
}

AssociationCandidate WallAssociator::evaluate(const DetectedWall& wall, std::size_t face_index, double l) const {
  const WallFace& face = faces_[face_index];
  AssociationCandidate c;
  c.face_index = face_index;
  // Signed azimuth difference: opposite normals give ~pi, so a back face is penalized, never aligned.
  c.delta_theta = std::abs(wrapAngle(std::atan2(wall.normal.y(), wall.normal.x()) -
                                     std::atan2(face.normal.y(), face.normal.x())));
  c.delta_d = std::abs(face.signedDistance(0.5 * (wall.p0 + wall.p1)));
  const double sigma = saturationBlend(l);
  c.delta_d_effective = (1.0 - sigma) * c.delta_d + sigma * std::min(c.delta_d, params_.d_sat_m);
  // Overlap: the detected extent projected on the face's line, intersected with the face.
  const Eigen::Vector2d dir = face.direction();
  const double a = (wall.p0 - face.p0).dot(dir), b = (wall.p1 - face.p0).dot(dir);
  const double lo = std::min(a, b), hi = std::max(a, b);
  const double inside = std::max(0.0, std::min(hi, face.length()) - std::max(lo, 0.0));
  c.overlap = hi - lo > 1e-9 ? inside / (hi - lo) : (lo >= 0.0 && lo <= face.length() ? 1.0 : 0.0);
  c.score = params_.w_angle * c.delta_theta + params_.w_distance * c.delta_d_effective + params_.w_overlap * (1.0 - c.overlap);
  return c;
}

AssociationResult WallAssociator::associate(const DetectedWall& wall, double l) const {
  AssociationResult result;
  result.travelled_length_m = l;
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    const AssociationCandidate c = evaluate(wall, i, l);
    const double g = gate(faces_[i].wall_class, l);
    if (c.delta_d > g) continue;
    // The same gate along the face: drift moves a wall along its line as much as across it (our choice;
    // without it a collinear face anywhere on the line would be a candidate).
    const Eigen::Vector2d dir = faces_[i].direction();
    const double a = (wall.p0 - faces_[i].p0).dot(dir), b = (wall.p1 - faces_[i].p0).dot(dir);
    const double gap = std::max({0.0, std::min(a, b) - faces_[i].length(), -std::max(a, b)});
    if (gap > g) continue;
    result.candidates.push_back(c);
  }
  std::sort(result.candidates.begin(), result.candidates.end(),
            [](const auto& x, const auto& y) { return x.score < y.score; });
  if (result.candidates.empty()) return result;
  const WallFace& best_face = faces_[result.candidates.front().face_index];
  const double max_angle = params_.competitor_angle_deg * M_PI / 180.0;
  if (!params_.hidden_faces_compete) {
    std::erase_if(result.candidates, [&](const AssociationCandidate& c) {
      return hiddenBehind(faces_[c.face_index], best_face, params_.hidden_face_depth_m, max_angle);
    });
  }
  const AssociationCandidate& best = result.candidates.front();
  result.gate_m = gate(best_face.wall_class, l);
  if (best.score > ceiling(best_face.wall_class)) {
    result.outcome = AssociationOutcome::AboveCeiling;
    return result;
  }
  if (result.candidates.size() > 1 && result.candidates[1].score < params_.runner_up_margin * best.score) {
    result.outcome = AssociationOutcome::RunnerUpTooClose;
    return result;
  }
  for (std::size_t k = 1; k < result.candidates.size(); ++k) {
    const AssociationCandidate& c = result.candidates[k];
    if (faces_[c.face_index].wall_class != best_face.wall_class) continue;
    // A rival competes for the same extent, faces the same way and sits at a comparable distance;
    // collinear pieces of the face beyond a door (overlap 0) do not compete.
    if (c.overlap > 0.0 && c.delta_theta <= max_angle &&
        c.delta_d <= params_.competitor_distance_ratio * best.delta_d + params_.competitor_distance_m) {
      result.outcome = AssociationOutcome::SameClassCompetitor;
      return result;
    }
  }
  if (params_.max_partition_m > 0.0) {
    for (std::size_t k = 1; k < result.candidates.size(); ++k) {
      const AssociationCandidate& c = result.candidates[k];
      // Seen from the best face's side, a surface where the partition's far face is: the near face
      // was not built where it is drawn (a side not boarded yet), and matching it would pull the map
      // across the partition's thickness.
      const double behind = -best_face.signedDistance(faces_[c.face_index].midpoint());
      if (c.overlap > 0.0 && c.delta_theta >= M_PI - max_angle && c.delta_d < best.delta_d && behind > 0.0 &&
          behind <= params_.max_partition_m) {
        result.outcome = AssociationOutcome::BehindOpposedFace;
        return result;
      }
    }
  }
  result.outcome = AssociationOutcome::Accepted;
  result.face_index = best.face_index;
  return result;
}

}  // namespace mvp
