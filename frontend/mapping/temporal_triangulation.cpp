#include "frontend/mapping/temporal_triangulation.hpp"

#include <algorithm>
#include <numbers>

#include "frontend/geometry/bearing_triangulation.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<bool> mapped(const KeyFrame& keyframe, std::size_t camera) {
  std::vector<bool> taken;
  for (const auto& point : keyframe.points[camera]) taken.push_back(point.has_value());
  return taken;
}

}  // namespace

TemporalTriangulationParams TemporalTriangulationParams::fromConfig(const ConfigNode& node) {
  TemporalTriangulationParams p;
  p.matcher = EpipolarMatcherParams::fromConfig(node.child("matcher", true));
  p.min_parallax_deg = node.getInRange<double>("min_parallax_deg", p.min_parallax_deg, 0.0, 45.0);
  p.max_ray_error_deg = node.getInRange<double>("max_ray_error_deg", p.max_ray_error_deg, 0.01, 10.0);
  p.min_baseline_m = node.getInRange<double>("min_baseline_m", p.min_baseline_m, 0.0, 10.0);
  return p;
}

TriangulationCounts triangulateBetweenKeyFrames(Map& map, KeyFrameId a, KeyFrameId b, const Rig& rig,
                                                const TemporalTriangulationParams& params) {
  TriangulationCounts counts;
  counts.created_per_camera.assign(rig.cameras.size(), 0);
  const KeyFrame& kf_a = map.keyFrame(a);
  const KeyFrame& kf_b = map.keyFrame(b);
  const std::size_t cameras = std::min({rig.cameras.size(), kf_a.cameras.size(), kf_b.cameras.size()});
  for (std::size_t c = 0; c < cameras; ++c) {
    const SE3 T_world_a = kf_a.T_world_cam(rig.cameras[c].T_imu_cam);
    const SE3 T_world_b = kf_b.T_world_cam(rig.cameras[c].T_imu_cam);
    const SE3 T_a_b = T_world_a.inverse() * T_world_b;
    if (T_a_b.translation().norm() < params.min_baseline_m) continue;
    const CameraFeatures& fa = kf_a.cameras[c];
    const CameraFeatures& fb = kf_b.cameras[c];
    const std::vector<bool> skip_a = mapped(kf_a, c), skip_b = mapped(kf_b, c);
    const std::vector<BearingMatch> matches = matchAlongEpipolar(fa, fb, T_a_b.inverse(), params.matcher, &skip_a, &skip_b);
    counts.matched += matches.size();
    for (const BearingMatch& m : matches) {
      const int level = std::max(fa.keypoints[static_cast<std::size_t>(m.a)].octave, fb.keypoints[static_cast<std::size_t>(m.b)].octave);
      const TriangulationChecks checks{params.min_parallax_deg * kDeg, params.max_ray_error_deg * kDeg * fa.pyramid.scale(level)};
      const auto point = triangulateBearings(fa.bearings[static_cast<std::size_t>(m.a)], fb.bearings[static_cast<std::size_t>(m.b)],
                                             T_a_b, checks);
      if (!point) continue;
      const MapPointId id = map.addMapPoint(T_world_a * point->p_a, {a, static_cast<int>(c), m.a}, rig);
      map.addObservation(id, {b, static_cast<int>(c), m.b});
      map.updateDescriptor(id);
      map.updateNormalAndDistances(id, rig);
      ++counts.created;
      ++counts.created_per_camera[c];
    }
  }
  return counts;
}

}  // namespace mvp
