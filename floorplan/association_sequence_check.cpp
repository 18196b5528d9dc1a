#include "floorplan/association_sequence_check.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "core/error.hpp"
#include "floorplan/drift_tracker.hpp"
#include "floorplan/face_index.hpp"

namespace mvp {
namespace {

constexpr double kDeg = M_PI / 180.0;

// What the camera has seen of one plan face so far.
struct FaceTrack {
  int observations = 0;
  double t_min = 1e300, t_max = -1e300;  // seen extent along the face, metres from p0
  bool emitted = false;
  double offset_m = 0.0, yaw_rad = 0.0;  // as-built deviation of this wall
};

// The wall hit by a ray from `origin`: the first wall pixel along it within the depth band, snapped to the
// nearest wall surface that faces the camera.
std::optional<std::pair<std::size_t, double>> castRay(const FloorPlan& raster, const FaceIndex& index,
                                                      const std::vector<WallFace>& faces, const Eigen::Vector2d& origin,
                                                      const Eigen::Vector2d& dir, const SequenceCheckOptions& o) {
  const double step = raster.resolution_m;
  for (double r = step; r <= o.depth_max_m; r += step) {
    const Eigen::Vector2d p = origin + r * dir;
    const auto px = raster.pixelAt(p);
    if (!px) return std::nullopt;
    if (raster.walls.at<unsigned char>(*px) == 0) continue;
    if (r < o.depth_min_m) return std::nullopt;
    const auto face = index.nearest(p, 3.0 * step, [&](const WallFace& f) { return f.normal.dot(origin - p) > 0.0; });
    if (!face) return std::nullopt;
    return std::make_pair(*face, (p - faces[*face].p0).dot(faces[*face].direction()));
  }
  return std::nullopt;
}

bool sameFace(const WallFace& a, const WallFace& b) {
  if (a.normal.dot(b.normal) < 0.98) return false;
  if (std::abs(b.signedDistance(a.p0)) > 0.03 || std::abs(b.signedDistance(a.p1)) > 0.03) return false;
  const Eigen::Vector2d dir = b.direction();
  const double s0 = (a.p0 - b.p0).dot(dir), s1 = (a.p1 - b.p0).dot(dir);
  return std::min(std::max(s0, s1), b.length()) > std::max(std::min(s0, s1), 0.0);
}

}  // namespace

void SequenceCheckResult::add(const SequenceCheckResult& o) {
  detected += o.detected;
  accepted += o.accepted;
  correct += o.correct;
  no_candidate += o.no_candidate;
  above_ceiling += o.above_ceiling;
  runner_up += o.runner_up;
  competitor += o.competitor;
  travelled_m += o.travelled_m;
  max_drift_m = std::max(max_drift_m, o.max_drift_m);
}

SequenceSite planDerivedSite(const FloorPlan& plan) {
  SequenceSite site;
  site.raster = &plan;
  site.draw_asbuilt_deviations = true;
  for (std::size_t i = 0; i < plan.faces.size(); ++i) site.walls.push_back({plan.faces[i], i});
  return site;
}

SequenceSite simulatedSite(const FloorPlan& plan, const FloorPlan& as_built, const nlohmann::json& walls_gt,
                           const std::string& source) {
  std::unordered_map<int, std::size_t> by_id;
  for (std::size_t i = 0; i < plan.faces.size(); ++i) by_id.emplace(plan.faces[i].id, i);
  SequenceSite site;
  site.raster = &as_built;
  const nlohmann::json& walls = walls_gt.at("walls");
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const nlohmann::json& w = walls[k];
    const auto face = by_id.find(w.at("id").get<int>());
    if (face == by_id.end()) {
      throw Error(source, "walls[" + std::to_string(k) + "].id", "no plan face has id " + w.at("id").dump());
    }
    WallFace surface = plan.faces[face->second];
    surface.p0 = {w.at("p0")[0].get<double>(), w.at("p0")[1].get<double>()};
    surface.p1 = {w.at("p1")[0].get<double>(), w.at("p1")[1].get<double>()};
    site.walls.push_back({surface, face->second});
  }
  return site;
}

SequenceCheckResult runAssociationSequenceCheck(const FloorPlan& plan, const SequenceSite& site,
                                                const std::vector<TrajectorySample>& trajectory,
                                                const AssociationParams& params, const SequenceCheckOptions& o) {
  const std::vector<WallFace>& faces = plan.faces;
  std::vector<WallFace> surfaces;
  for (const SiteWall& wall : site.walls) surfaces.push_back(wall.surface);
  const FaceIndex index(surfaces, 1.0);
  const WallAssociator associator(params, faces);
  DriftTracker tracker(params.parallel_dot, params.initial_length_m);
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);

  std::vector<FaceTrack> tracks(surfaces.size());
  if (site.draw_asbuilt_deviations) {
    for (auto& track : tracks) {
      track.offset_m = o.asbuilt_offset_sigma_m * gauss(rng);
      track.yaw_rad = o.asbuilt_yaw_sigma_deg * kDeg * gauss(rng);
    }
  }
  SequenceCheckResult result;
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();  // estimate - truth, position
  double drift_yaw = 0.0, drift_heading = 2.0 * M_PI * std::uniform_real_distribution<double>(0, 1)(rng);
  Eigen::Vector2d last = trajectory.empty() ? Eigen::Vector2d::Zero() : trajectory.front().position;
  bool first = true;
  for (const auto& sample : trajectory) {
    const double moved = (sample.position - last).norm();
    if (!first && moved < o.keyframe_spacing_m) continue;
    first = false;
    last = sample.position;
    // Drift: a persistent, slowly turning direction at ~drift_fraction of the distance, plus yaw noise.
    drift_heading += o.drift_heading_walk_rad * gauss(rng);
    drift += o.drift_fraction * moved * Eigen::Vector2d(std::cos(drift_heading), std::sin(drift_heading));
    drift_yaw += o.yaw_drift_deg_per_sqrt_m * kDeg * std::sqrt(moved) * gauss(rng);
    tracker.addTravel(moved);
    result.travelled_m += moved;
    result.max_drift_m = std::max(result.max_drift_m, drift.norm());

    std::vector<int> seen_now(surfaces.size(), 0);
    for (int k = 0; k < o.rays; ++k) {
      const double a = 2.0 * M_PI * k / o.rays;
      const auto hit = castRay(*site.raster, index, surfaces, sample.position, {std::cos(a), std::sin(a)}, o);
      if (!hit) continue;
      FaceTrack& track = tracks[hit->first];
      track.t_min = std::min(track.t_min, hit->second);
      track.t_max = std::max(track.t_max, hit->second);
      seen_now[hit->first] = 1;
    }
    const Eigen::Rotation2Dd est_rot(drift_yaw);
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      FaceTrack& track = tracks[i];
      track.observations += seen_now[i];
      if (track.emitted || track.observations < o.min_observations ||
          track.t_max - track.t_min < o.min_visible_extent_m) {
        continue;
      }
      track.emitted = true;
      // The wall seen (its surface moved and turned by any drawn deviation), fitted with noise, then placed
      // through the drifting estimate: p_est = c_true + drift + R(drift_yaw) (p - c_true).
      const WallFace& surface = surfaces[i];
      const double t0 = std::max(0.0, track.t_min), t1 = std::min(surface.length(), track.t_max);
      const Eigen::Vector2d mid = surface.p0 + surface.direction() * (0.5 * (t0 + t1));
      const double yaw = track.yaw_rad + o.fit_yaw_sigma_deg * kDeg * gauss(rng);
      const double offset = track.offset_m + o.fit_offset_sigma_m * gauss(rng);
      const Eigen::Rotation2Dd wall_rot(yaw);
      const Eigen::Vector2d centre = mid + offset * surface.normal;
      auto place = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d built = centre + wall_rot * (p - mid);
        return Eigen::Vector2d(sample.position + drift + est_rot * (built - sample.position));
      };
      DetectedWall wall;
      wall.id = static_cast<int>(i);
      wall.p0 = place(surface.p0 + surface.direction() * t0);
      wall.p1 = place(surface.p0 + surface.direction() * t1);
      wall.normal = est_rot * (wall_rot * surface.normal);
      ++result.detected;
      const AssociationResult match = associator.associate(wall, tracker.lengthSince(wall.normal));
      switch (match.outcome) {
        case AssociationOutcome::NoCandidate: ++result.no_candidate; continue;
        case AssociationOutcome::AboveCeiling: ++result.above_ceiling; continue;
        case AssociationOutcome::RunnerUpTooClose: ++result.runner_up; continue;
        case AssociationOutcome::SameClassCompetitor: ++result.competitor; continue;
        case AssociationOutcome::BehindOpposedFace: ++result.behind_opposed; continue;
        case AssociationOutcome::Accepted: break;
      }
      ++result.accepted;
      const std::size_t realized = site.walls[i].plan_face;
      const WallFace& matched = associator.faces()[*match.face_index];  // the associator's own list
      result.correct += (matched.id == faces[realized].id || sameFace(faces[realized], matched));
      if (matched.wall_class == WallClass::Exterior) tracker.acceptExterior(matched.normal);
      if (o.correct_on_accept) {
        // The integration stage pulls the estimate onto the matched face along its normal only.
        drift -= matched.signedDistance(0.5 * (wall.p0 + wall.p1)) * matched.normal;
      }
    }
  }
  return result;
}

}  // namespace mvp
