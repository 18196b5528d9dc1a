#include "frontend/initialization/monocular_map_initializer.hpp"

#include <algorithm>
#include <numbers>

#include "core/error.hpp"
#include "core/median.hpp"

namespace mvp {

MonocularMapInitializerParams MonocularMapInitializerParams::fromConfig(const ConfigNode& node) {
  MonocularMapInitializerParams p;
  p.camera = node.getInRange<int>("camera", p.camera, 0, 16);
  p.matcher = WindowMatcherParams::fromConfig(node.child("matcher", true));
  p.two_view = TwoViewInitializerParams::fromConfig(node.child("two_view", true));
  if (node.has("strategies")) {
    p.strategies.clear();
    const std::vector<std::string> names = node.get<std::vector<std::string>>("strategies");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string& name = names[i];
      if (name == "cross_camera_seed") {
        // One frame suffices for it, two for the others: it can only come first.
        if (i != 0) node.fail("strategies", "cross_camera_seed works on one frame and must come first");
        p.seed_across_cameras = true;
      } else if (name == "two_view") {
        p.strategies.push_back(TwoViewStrategy::kStandard);
      } else if (name == "gyro_two_view") {
        p.strategies.push_back(TwoViewStrategy::kGyroAided);
      } else {
        node.fail("strategies", "expected cross_camera_seed, two_view or gyro_two_view, got '" + name + "'");
      }
    }
    if (p.strategies.empty()) node.fail("strategies", "needs at least one two-view strategy (two_view or gyro_two_view)");
  }
  return p;
}

const char* strategyName(TwoViewStrategy strategy) {
  return strategy == TwoViewStrategy::kGyroAided ? "gyro_two_view" : "two_view";
}

MonocularMapInitResult initializeMonocularMap(Map& map, const RigFrame& a, const RigFrame& b, const Rig& rig,
                                              const Eigen::Matrix3d& dR_imu, const SE3& T_world_imu_a,
                                              const MonocularMapInitializerParams& params) {
  const std::size_t c = static_cast<std::size_t>(params.camera);
  if (c >= rig.cameras.size() || c >= a.cameras.size() || c >= b.cameras.size()) {
    throw Error("monocular map initialization", "", "no camera " + std::to_string(c) + " in the rig or the frames");
  }
  const RigCamera& camera = rig.cameras[c];
  const Eigen::Matrix3d R_imu_cam = camera.T_imu_cam.rotation();
  // Rotation taking camera-a bearings to camera-b bearings.
  const Eigen::Matrix3d R_b_a = R_imu_cam.transpose() * dR_imu.transpose() * R_imu_cam;
  const std::vector<BearingMatch> matches = matchInWindow(a.cameras[c], b.cameras[c], *camera.model, R_b_a, params.matcher);

  MonocularMapInitResult result;
  result.matches = matches.size();
  std::vector<Eigen::Vector3d> fa, fb;
  for (const BearingMatch& m : matches) {
    fa.push_back(a.cameras[c].bearings[static_cast<std::size_t>(m.a)]);
    fb.push_back(b.cameras[c].bearings[static_cast<std::size_t>(m.b)]);
  }
  std::vector<double> parallaxes;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const Eigen::Vector3d turned = R_b_a * fa[i];
    parallaxes.push_back(std::atan2(turned.cross(fb[i]).norm(), turned.dot(fb[i])) * 180.0 / std::numbers::pi);
  }
  if (!parallaxes.empty()) {
    result.parallax_after_gyro_deg = upperMedian(std::move(parallaxes));
  }
  TwoViewResult two_view;
  for (const TwoViewStrategy strategy : params.strategies) {
    two_view = strategy == TwoViewStrategy::kGyroAided
                   ? initializeTwoViewWithRotation(fa, fb, R_b_a.transpose(), params.two_view)
                   : initializeTwoView(fa, fb, params.two_view);
    result.strategy = strategy;
    if (two_view.success) break;
  }
  if (!two_view.success) {
    result.failure = two_view.failure;
    return result;
  }

  const SE3 T_world_cam_a = T_world_imu_a * camera.T_imu_cam;
  const SE3 T_world_imu_b = T_world_cam_a * two_view.T_a_b * camera.T_imu_cam.inverse();
  KeyFrame first;
  first.t = a.t;
  first.T_world_imu = T_world_imu_a;
  first.cameras = a.cameras;
  result.first = map.addKeyFrame(std::move(first));
  KeyFrame second;
  second.t = b.t;
  second.T_world_imu = T_world_imu_b;
  second.cameras = b.cameras;
  second.previous = result.first;
  result.second = map.addKeyFrame(std::move(second));
  for (std::size_t i = 0; i < matches.size(); ++i) {
    if (!two_view.triangulated[i]) continue;
    const MapPointId id = map.addMapPoint(T_world_cam_a * two_view.points[i], {result.first, params.camera, matches[i].a}, rig);
    map.addObservation(id, {result.second, params.camera, matches[i].b});
    map.updateDescriptor(id);
    map.updateNormalAndDistances(id, rig);
    ++result.points;
  }
  result.success = true;
  return result;
}

}  // namespace mvp
