#include "semantics/wall_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/pose4dof.hpp"

namespace mvp {
namespace {

Eigen::Vector2d horizontalNormal(const VerticalPlane& plane) { return plane.normal().head<2>(); }

// Interval of a segment along the direction `along`.
std::pair<double, double> interval(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& along) {
  const double a = along.dot(p0), b = along.dot(p1);
  return {std::min(a, b), std::max(a, b)};
}

}  // namespace

const char* toString(WallState state) {
  switch (state) {
    case WallState::Confirmed: return "confirmed";
    case WallState::Rejected: return "rejected";
    case WallState::Tentative: break;
  }
  return "tentative";
}

WallTrackParams WallTrackParams::fromConfig(const ConfigNode& node) {
  WallTrackParams p;
  p.angle_tolerance_deg = node.getInRange<double>("angle_tolerance_deg", p.angle_tolerance_deg, 0.0, 90.0);
  p.distance_tolerance_m = node.getInRange<double>("distance_tolerance_m", p.distance_tolerance_m, 0.0, 100.0);
  p.extent_gap_m = node.getInRange<double>("extent_gap_m", p.extent_gap_m, 0.0, 100.0);
  p.confirm_fits = node.getInRange<int>("confirm_fits", p.confirm_fits, 1, 10000);
  p.drop_after_keyframes = node.getInRange<int>("drop_after_keyframes", p.drop_after_keyframes, 1, 1000000);
  return p;
}

bool WallTracker::sameWall(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                           const TrackedWall& wall) const {
  if (std::abs(wrapAngle(plane.azimuth - wall.plane.azimuth)) > params_.angle_tolerance_deg * M_PI / 180.0) {
    return false;
  }
  const Eigen::Vector2d n = horizontalNormal(wall.plane);
  if (std::abs(n.dot(0.5 * (p0 + p1)) - wall.plane.distance) > params_.distance_tolerance_m) return false;
  const Eigen::Vector2d along(-n.y(), n.x());
  const auto [a0, a1] = interval(p0, p1, along);
  const auto [b0, b1] = interval(wall.p0, wall.p1, along);
  return std::max(a0, b0) - std::min(a1, b1) <= params_.extent_gap_m;
}

// `other`'s fits join `into`: the better-supported plane wins, extents are united on it.
void WallTracker::absorb(TrackedWall* into, TrackedWall&& other) const {
  if (other.best_inliers > into->best_inliers) {
    into->plane = other.plane;
    into->best_inliers = other.best_inliers;
  }
  const Eigen::Vector2d n = horizontalNormal(into->plane);
  const Eigen::Vector2d along(-n.y(), n.x());
  const auto [a0, a1] = interval(into->p0, into->p1, along);
  const auto [b0, b1] = interval(other.p0, other.p1, along);
  const Eigen::Vector2d foot = into->plane.distance * n;
  into->p0 = foot + std::min(a0, b0) * along;
  into->p1 = foot + std::max(a1, b1) * along;
  into->z_min = std::min(into->z_min, other.z_min);
  into->z_max = std::max(into->z_max, other.z_max);
  into->sight_lines.add(other.sight_lines);
  for (WallMeasurement& m : other.measurements) {
    const auto same = std::find_if(into->measurements.begin(), into->measurements.end(),
                                   [&](const WallMeasurement& k) { return k.keyframe == m.keyframe; });
    if (same == into->measurements.end()) into->measurements.push_back(m);
    else if (m.inliers > same->inliers) *same = m;
  }
  std::sort(into->measurements.begin(), into->measurements.end(),
            [](const WallMeasurement& a, const WallMeasurement& b) { return a.keyframe < b.keyframe; });
  into->last_keyframe = std::max(into->last_keyframe, other.last_keyframe);
  into->last_update = std::max(into->last_update, other.last_update);
  if (into->state != WallState::Rejected &&
      (other.state == WallState::Confirmed || static_cast<int>(into->measurements.size()) >= params_.confirm_fits)) {
    into->state = WallState::Confirmed;
  }
}

void WallTracker::mergeDuplicates() {
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    for (std::size_t j = i + 1; j < walls_.size();) {
      if (sameWall(walls_[j].plane, walls_[j].p0, walls_[j].p1, walls_[i])) {
        absorb(&walls_[i], std::move(walls_[j]));
        walls_.erase(walls_.begin() + static_cast<long>(j));
      } else {
        ++j;
      }
    }
  }
}

void WallTracker::update(std::uint64_t keyframe, const SE3& T_world_body, const std::vector<FittedWall>& fits) {
  ++keyframes_seen_;
  const Eigen::Matrix3d R = T_world_body.rotation();
  for (const FittedWall& fit : fits) {
    TrackedWall seen;
    seen.plane = fit.plane;
    seen.p0 = fit.p0;
    seen.p1 = fit.p1;
    seen.z_min = fit.z_min;
    seen.z_max = fit.z_max;
    seen.best_inliers = static_cast<int>(fit.inliers.size());
    seen.last_keyframe = keyframe;
    seen.last_update = keyframes_seen_;
    const Eigen::Vector3d n_w = fit.plane.normal();
    seen.measurements.push_back(
        {keyframe, R.transpose() * n_w, fit.plane.distance - n_w.dot(T_world_body.translation()), seen.best_inliers});
    const auto known = std::find_if(walls_.begin(), walls_.end(),
                                    [&](const TrackedWall& w) { return sameWall(fit.plane, fit.p0, fit.p1, w); });
    if (known != walls_.end()) {
      absorb(&*known, std::move(seen));
    } else {
      seen.id = next_id_++;
      seen.state = params_.confirm_fits <= 1 ? WallState::Confirmed : WallState::Tentative;
      walls_.push_back(std::move(seen));
    }
  }
  mergeDuplicates();
  walls_.erase(std::remove_if(walls_.begin(), walls_.end(),
                              [&](const TrackedWall& w) {
                                return w.state == WallState::Tentative &&
                                       keyframes_seen_ - w.last_update >=
                                           static_cast<std::uint64_t>(params_.drop_after_keyframes);
                              }),
               walls_.end());
}

std::vector<const TrackedWall*> WallTracker::confirmed() const {
  std::vector<const TrackedWall*> out;
  for (const TrackedWall& w : walls_) {
    if (w.state == WallState::Confirmed) out.push_back(&w);
  }
  return out;
}

std::size_t WallTracker::judge(const std::function<bool(TrackedWall&)>& seen_through) {
  std::size_t rejected = 0;
  for (TrackedWall& wall : walls_) {
    if (seen_through(wall)) {
      wall.state = WallState::Rejected;
      ++rejected;
    } else if (wall.state == WallState::Rejected) {
      wall.state = static_cast<int>(wall.measurements.size()) >= params_.confirm_fits ? WallState::Confirmed
                                                                                       : WallState::Tentative;
    }
  }
  return rejected;
}

std::size_t WallTracker::splitAtDoorways(const std::function<std::optional<Doorway>(const TrackedWall&)>& doorway) {
  std::vector<TrackedWall> pieces;
  for (TrackedWall& wall : walls_) {
    if (wall.state == WallState::Rejected) continue;
    const std::optional<Doorway> door = doorway(wall);
    if (!door) continue;
    const Eigen::Vector2d start = wall.p0, u = (wall.p1 - wall.p0).normalized();
    TrackedWall near = wall, far = wall;
    near.p1 = start + door->from_m * u;
    far.p0 = start + door->to_m * u;
    near.stretches = wall.stretches.substr(0, door->begin);
    far.stretches = wall.stretches.substr(std::min(door->end, wall.stretches.size()));
    const auto keep = [&](std::vector<Eigen::Vector2d>* points, bool near_side) {
      std::erase_if(*points, [&](const Eigen::Vector2d& p) {
        const double t = u.dot(p - start);
        return near_side ? t > door->from_m : t < door->to_m;
      });
    };
    keep(&near.sight_lines.through, true);
    keep(&near.sight_lines.ending, true);
    keep(&far.sight_lines.through, false);
    keep(&far.sight_lines.ending, false);
    if (far.sight_lines.ending.size() > near.sight_lines.ending.size()) std::swap(near, far);
    far.id = next_id_++;
    wall = std::move(near);
    pieces.push_back(std::move(far));
  }
  const std::size_t split = pieces.size();
  for (TrackedWall& piece : pieces) walls_.push_back(std::move(piece));
  return split;
}

std::size_t WallTracker::trimEnds(const std::function<std::pair<double, double>(const TrackedWall&)>& open_ends,
                                  const std::function<std::string(const TrackedWall&)>& stretches) {
  std::size_t trimmed = 0;
  for (TrackedWall& wall : walls_) {
    if (wall.state == WallState::Rejected) continue;
    const auto [at_p0, at_p1] = open_ends(wall);
    if (at_p0 <= 0.0 && at_p1 <= 0.0) continue;
    const double length = (wall.p1 - wall.p0).norm();
    const Eigen::Vector2d start = wall.p0, u = (wall.p1 - wall.p0) / length;
    wall.p0 = start + at_p0 * u;
    wall.p1 = start + (length - at_p1) * u;
    wall.stretches = stretches(wall);
    ++trimmed;
  }
  return trimmed;
}

void WallTracker::carry(const std::map<std::uint64_t, SE3>& delta_by_keyframe) {
  for (TrackedWall& wall : walls_) {
    const auto it = delta_by_keyframe.find(bestMeasurement(wall).keyframe);
    if (it != delta_by_keyframe.end()) wall = movedBy(wall, it->second);
  }
}

void WallTracker::rescale(double scale) {
  for (TrackedWall& wall : walls_) {
    wall = scaledBy(wall, scale);
    // The refinement scales about the camera centres, the body origin this distance is measured from
    // a lever away: it changes by (scale - 1) x lever more, a millimetre at the refinements' 1 %.
    for (WallMeasurement& m : wall.measurements) m.distance_body *= scale;
  }
}

TrackedWall movedBy(const TrackedWall& wall, const SE3& delta) {
  TrackedWall moved = wall;
  const auto move = [&](const Eigen::Vector2d& p) { return Eigen::Vector3d(delta * Eigen::Vector3d(p.x(), p.y(), 0.0)); };
  const Eigen::Vector3d p0 = move(wall.p0), p1 = move(wall.p1);
  moved.plane = VerticalPlane::throughPoint(delta.rotation() * wall.plane.normal(), 0.5 * (p0 + p1));
  const Eigen::Vector2d n = horizontalNormal(moved.plane);
  const Eigen::Vector2d along(-n.y(), n.x());
  const Eigen::Vector2d foot = moved.plane.distance * n;
  moved.p0 = foot + along.dot(p0.head<2>()) * along;
  moved.p1 = foot + along.dot(p1.head<2>()) * along;
  for (auto* points : {&moved.sight_lines.through, &moved.sight_lines.ending}) {
    for (Eigen::Vector2d& p : *points) p = move(p).head<2>();
  }
  return moved;
}

TrackedWall scaledBy(const TrackedWall& wall, double scale) {
  TrackedWall scaled = wall;  // about the origin the plane keeps its azimuth
  scaled.plane.distance *= scale;
  scaled.p0 *= scale;
  scaled.p1 *= scale;
  scaled.z_min *= scale;
  scaled.z_max *= scale;
  for (auto* points : {&scaled.sight_lines.through, &scaled.sight_lines.ending}) {
    for (Eigen::Vector2d& p : *points) p *= scale;
  }
  return scaled;
}

const WallMeasurement& bestMeasurement(const TrackedWall& wall) {
  return *std::max_element(wall.measurements.begin(), wall.measurements.end(),
                           [](const WallMeasurement& a, const WallMeasurement& b) { return a.inliers < b.inliers; });
}

}  // namespace mvp
