#include "frontend/mapping/local_bundle_adjustment.hpp"

#include <cmath>
#include <optional>
#include <set>

#include "backend/factor_error.hpp"
#include "backend/factor_graph.hpp"
#include "backend/optimizer.hpp"
#include "backend/values.hpp"
#include "core/error.hpp"
#include "factors/reprojection_factor.hpp"

namespace mvp {

LocalBundleAdjustmentParams LocalBundleAdjustmentParams::fromConfig(const ConfigNode& node) {
  LocalBundleAdjustmentParams p;
  p.pixel_sigma = node.getInRange<double>("pixel_sigma", p.pixel_sigma, 0.01, 100.0);
  p.chi2_threshold = node.getInRange<double>("chi2_threshold", p.chi2_threshold, 0.1, 1000.0);
  p.max_iterations = node.getInRange<int>("max_iterations", p.max_iterations, 1, 1000);
  return p;
}

LocalBundleAdjustmentSummary localBundleAdjustment(Map& map, const std::vector<KeyFrameId>& window, const Rig& rig,
                                                   const LocalBundleAdjustmentParams& params) {
  const std::set<KeyFrameId> free(window.begin(), window.end());
  std::set<MapPointId> points;
  for (const KeyFrameId id : free) {
    for (const auto& camera : map.keyFrame(id).points) {
      for (const auto& point : camera) {
        if (point) points.insert(*point);
      }
    }
  }
  std::set<KeyFrameId> fixed;
  for (const MapPointId id : points) {
    for (const Observation& o : map.mapPoint(id).observations) {
      if (!free.count(o.keyframe)) fixed.insert(o.keyframe);
    }
  }
  if (fixed.empty() && free.size() < 2) {
    throw Error("local bundle adjustment", "", "nothing holds the gauge: one keyframe and no fixed observer");
  }

  Values values;
  FactorGraph graph;
  for (const KeyFrameId id : free) values.insertPose(X(id), map.keyFrame(id).T_world_imu);
  for (const KeyFrameId id : fixed) {
    values.insertPose(X(id), map.keyFrame(id).T_world_imu);
    graph.fix(X(id));
  }
  // Without fixed observers the oldest window keyframe holds the gauge.
  if (fixed.empty()) graph.fix(X(*free.begin()));

  // Every observation, with its factor in the graph or, when its point does not project at the start
  // (at the edge of the field of view), kept aside and only judged after the solve.
  struct Link {
    MapPointId point;
    Observation observation;
    std::optional<FactorId> in_graph;
    std::unique_ptr<Factor> aside;
  };
  std::vector<Link> links;
  const double huber = std::sqrt(params.chi2_threshold);
  for (const MapPointId id : points) {
    const MapPoint& point = map.mapPoint(id);
    values.insertPoint(L(id), point.position);
    for (const Observation& o : point.observations) {
      const CameraFeatures& features = map.keyFrame(o.keyframe).cameras[static_cast<std::size_t>(o.camera)];
      const cv::KeyPoint& kp = features.keypoints[static_cast<std::size_t>(o.keypoint)];
      auto factor = std::make_unique<ReprojectionFactor>(X(o.keyframe), L(id), rig.camera(static_cast<std::size_t>(o.camera)),
                                                         Eigen::Vector2d(kp.pt.x, kp.pt.y),
                                                         params.pixel_sigma * features.pyramid.scale(kp.octave));
      factor->setLoss(RobustLoss::huber(huber));
      if (whitenedSquaredError(*factor, values)) {
        links.push_back({id, o, graph.add(std::move(factor)), nullptr});
      } else {
        links.push_back({id, o, std::nullopt, std::move(factor)});
      }
    }
  }

  OptimizerOptions options;
  options.max_iterations = params.max_iterations;
  Optimizer optimizer(options);
  const OptimizationSummary solved = optimizer.optimize(graph, values);

  LocalBundleAdjustmentSummary summary;
  summary.keyframes_optimized = free.size() - (fixed.empty() ? 1 : 0);
  summary.keyframes_fixed = fixed.empty() ? 1 : fixed.size();
  summary.points = points.size();
  summary.observations = links.size();
  summary.initial_cost = solved.initial_cost;
  summary.final_cost = solved.final_cost;
  for (const KeyFrameId id : free) map.keyFrame(id).T_world_imu = values.pose(X(id));
  for (const MapPointId id : points) map.mapPoint(id).position = values.point(L(id));

  std::set<MapPointId> touched;
  for (const Link& link : links) {
    const std::optional<double> e = whitenedSquaredError(link.in_graph ? graph.factor(*link.in_graph) : *link.aside, values);
    if (e && *e <= params.chi2_threshold) continue;
    // The point may already be gone with its last observation.
    if (!map.hasMapPoint(link.point)) continue;
    map.eraseObservation(link.point, link.observation);
    ++summary.observations_removed;
    touched.insert(link.point);
  }
  for (const MapPointId id : points) {
    if (map.hasMapPoint(id)) map.updateNormalAndDistances(id, rig);
  }
  for (const MapPointId id : touched) {
    if (map.hasMapPoint(id)) map.updateDescriptor(id);
  }
  return summary;
}

}  // namespace mvp
