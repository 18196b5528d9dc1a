#include "frontend/mapping/local_bundle_adjustment.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <set>
#include <shared_mutex>

#include "backend/factor_error.hpp"
#include "backend/factor_graph.hpp"
#include "backend/optimizer.hpp"
#include "backend/values.hpp"
#include "core/error.hpp"
#include "factors/bias_prior_factor.hpp"
#include "factors/bias_random_walk_factor.hpp"
#include "factors/imu_preintegration_factor.hpp"
#include "factors/reprojection_factor.hpp"

namespace mvp {

LocalBundleAdjustmentParams LocalBundleAdjustmentParams::fromConfig(const ConfigNode& node) {
  LocalBundleAdjustmentParams p;
  p.pixel_sigma = node.getInRange<double>("pixel_sigma", p.pixel_sigma, 0.01, 100.0);
  p.chi2_threshold = node.getInRange<double>("chi2_threshold", p.chi2_threshold, 0.1, 1000.0);
  p.max_iterations = node.getInRange<int>("max_iterations", p.max_iterations, 1, 1000);
  p.reintegrate_bias_change = node.getInRange<double>("reintegrate_bias_change", p.reintegrate_bias_change, 0.0, 1.0);
  p.bias_prior_gyro = node.getInRange<double>("bias_prior_gyro", p.bias_prior_gyro, 1e-6, 10.0);
  p.bias_prior_accel = node.getInRange<double>("bias_prior_accel", p.bias_prior_accel, 1e-6, 10.0);
  p.plan_priors = node.get<bool>("plan_priors", p.plan_priors);
  p.plan_prior_weights = PlanPriorWeights::fromConfig(node.child("plan_prior", true), p.plan_prior_weights);
  return p;
}

namespace {

// The visual half of a bundle adjustment: the points the free keyframes observe, the observers outside
// the window (fixed), and one reprojection factor per observation.
class VisualTerms {
 public:
  VisualTerms(Map& map, const std::set<KeyFrameId>& free, const Rig& rig, const LocalBundleAdjustmentParams& params)
      : map_(map), rig_(rig), params_(params) {
    for (const KeyFrameId id : free) {
      if (!map.hasKeyFrame(id)) throw Error("local bundle adjustment", "", "keyframe " + std::to_string(id) + " is not in the map");
      for (const auto& camera : map.keyFrame(id).points) {
        for (const auto& point : camera) {
          if (point) points_.insert(*point);
        }
      }
    }
    for (const MapPointId id : points_) {
      for (const Observation& o : map.mapPoint(id).observations) {
        if (!free.count(o.keyframe)) fixed_observers_.insert(o.keyframe);
      }
    }
  }

  const std::set<KeyFrameId>& fixedObservers() const { return fixed_observers_; }
  const std::set<MapPointId>& points() const { return points_; }

  // Inserts the fixed observers (unless already in `values`) and the points, and adds the factors.
  // An observation whose point does not project at the start (the edge of the field of view) is kept
  // out of the solve and only judged after it.
  void addTo(FactorGraph& graph, Values& values) {
    for (const KeyFrameId id : fixed_observers_) {
      if (values.contains(X(id))) continue;
      values.insertPose(X(id), map_.keyFrame(id).T_world_imu);
      graph.fix(X(id));
    }
    const double huber = std::sqrt(params_.chi2_threshold);
    for (const MapPointId id : points_) {
      const MapPoint& point = map_.mapPoint(id);
      values.insertPoint(L(id), point.position);
      for (const Observation& o : point.observations) {
        const CameraFeatures& features = map_.keyFrame(o.keyframe).cameras[static_cast<std::size_t>(o.camera)];
        const cv::KeyPoint& kp = features.keypoints[static_cast<std::size_t>(o.keypoint)];
        auto factor = std::make_unique<ReprojectionFactor>(X(o.keyframe), L(id), rig_.camera(static_cast<std::size_t>(o.camera)),
                                                           Eigen::Vector2d(kp.pt.x, kp.pt.y),
                                                           params_.pixel_sigma * features.pyramid.scale(kp.octave));
        factor->setLoss(RobustLoss::huber(huber));
        if (whitenedSquaredError(*factor, values)) {
          links_.push_back({id, o, graph.add(std::move(factor)), nullptr});
        } else {
          links_.push_back({id, o, std::nullopt, std::move(factor)});
        }
      }
    }
  }

  // Writes the points back, erases the observations above the chi-square threshold and refreshes the
  // touched points. Returns how many observations were removed.
  std::size_t writeBack(const FactorGraph& graph, const Values& values) {
    for (const MapPointId id : points_) {
      if (map_.hasMapPoint(id)) map_.mapPoint(id).position = values.point(L(id));
    }
    std::set<MapPointId> touched;
    std::size_t removed = 0;
    for (const Link& link : links_) {
      const std::optional<double> e = whitenedSquaredError(link.in_graph ? graph.factor(*link.in_graph) : *link.aside, values);
      if (e && *e <= params_.chi2_threshold) continue;
      // The point may already be gone with its last observation, or (an unlocked solve) the observation
      // fused away meanwhile.
      if (!map_.hasMapPoint(link.point)) continue;
      const std::vector<Observation>& observations = map_.mapPoint(link.point).observations;
      if (std::find(observations.begin(), observations.end(), link.observation) == observations.end()) continue;
      map_.eraseObservation(link.point, link.observation);
      ++removed;
      touched.insert(link.point);
    }
    for (const MapPointId id : points_) {
      if (map_.hasMapPoint(id)) map_.updateNormalAndDistances(id, rig_);
    }
    for (const MapPointId id : touched) {
      if (map_.hasMapPoint(id)) map_.updateDescriptor(id);
    }
    return removed;
  }

  std::size_t observations() const { return links_.size(); }

 private:
  struct Link {
    MapPointId point;
    Observation observation;
    std::optional<FactorId> in_graph;
    std::unique_ptr<Factor> aside;
  };
  Map& map_;
  const Rig& rig_;
  const LocalBundleAdjustmentParams& params_;
  std::set<MapPointId> points_;
  std::set<KeyFrameId> fixed_observers_;
  std::vector<Link> links_;
};

// The locks of an UnlockedSolve; none without one (the caller holds the unique lock).
class SolveLocks {
 public:
  SolveLocks(Map& map, const UnlockedSolve* unlocked)
      : read_(map.mutex(), std::defer_lock), write_(map.mutex(), std::defer_lock), unlocked_(unlocked) {
    if (unlocked_) read_.lock();
  }
  void beforeSolve() {
    if (unlocked_) read_.unlock();
  }
  // Whether the solution may be written back (then the unique lock is held).
  bool beforeWriteBack() {
    if (!unlocked_) return true;
    write_.lock();
    return !unlocked_->still_valid || unlocked_->still_valid();
  }

 private:
  std::shared_lock<std::shared_mutex> read_;
  std::unique_lock<std::shared_mutex> write_;
  const UnlockedSolve* unlocked_;
};

OptimizationSummary solve(const FactorGraph& graph, Values& values, int max_iterations) {
  OptimizerOptions options;
  options.max_iterations = max_iterations;
  Optimizer optimizer(options);
  return optimizer.optimize(graph, values);
}

}  // namespace

LocalBundleAdjustmentSummary localBundleAdjustment(Map& map, const std::vector<KeyFrameId>& window, const Rig& rig,
                                                   const LocalBundleAdjustmentParams& params, const UnlockedSolve* unlocked) {
  SolveLocks locks(map, unlocked);
  const std::set<KeyFrameId> free(window.begin(), window.end());
  VisualTerms visual(map, free, rig, params);
  if (visual.fixedObservers().empty() && free.size() < 2) {
    throw Error("local bundle adjustment", "", "nothing holds the gauge: one keyframe and no fixed observer");
  }
  Values values;
  FactorGraph graph;
  for (const KeyFrameId id : free) values.insertPose(X(id), map.keyFrame(id).T_world_imu);
  // Without fixed observers the two oldest window keyframes hold the gauge: one fixes the frame, the
  // second the scale (with one alone the scale would be free and drift with every solve).
  std::size_t held = 0;
  if (visual.fixedObservers().empty()) {
    for (auto it = free.begin(); it != free.end() && held < 2; ++it, ++held) graph.fix(X(*it));
  }
  visual.addTo(graph, values);

  locks.beforeSolve();
  const OptimizationSummary solved = solve(graph, values, params.max_iterations);
  LocalBundleAdjustmentSummary summary;
  summary.keyframes_optimized = free.size() - held;
  summary.keyframes_fixed = held > 0 ? held : visual.fixedObservers().size();
  summary.points = visual.points().size();
  summary.observations = visual.observations();
  summary.initial_cost = solved.initial_cost;
  summary.final_cost = solved.final_cost;
  if (!locks.beforeWriteBack()) {
    summary.discarded = true;
    return summary;
  }
  for (const KeyFrameId id : free) {
    if (map.hasKeyFrame(id)) map.keyFrame(id).T_world_imu = values.pose(X(id));
  }
  summary.observations_removed = visual.writeBack(graph, values);
  return summary;
}

LocalBundleAdjustmentSummary localInertialBundleAdjustment(Map& map, const std::vector<KeyFrameId>& window,
                                                           const Rig& rig, const LocalBundleAdjustmentParams& params,
                                                           const UnlockedSolve* unlocked) {
  if (window.empty()) throw Error("local inertial bundle adjustment", "", "empty window");
  SolveLocks locks(map, unlocked);
  const std::set<KeyFrameId> free(window.begin(), window.end());
  VisualTerms visual(map, free, rig, params);
  Values values;
  FactorGraph graph;
  const auto insertState = [&](KeyFrameId id) {
    const KeyFrame& kf = map.keyFrame(id);
    values.insertPose(X(id), kf.T_world_imu);
    values.insertVelocity(V(id), kf.velocity);
    values.insertBias(B(id), kf.bias);
  };
  for (const KeyFrameId id : window) insertState(id);

  const KeyFrame& first = map.keyFrame(window.front());
  std::optional<KeyFrameId> before;
  if (first.previous && map.hasKeyFrame(*first.previous) && first.preintegration) {
    before = *first.previous;
    insertState(*before);
    graph.fix(X(*before));
    graph.fix(V(*before));
    graph.fix(B(*before));
  } else {
    graph.fix(X(window.front()));
    // The whole chain is free: without a prior the bias trades against the scale along straight walks
    // (ORB-SLAM3's full inertial BA keeps one too).
    graph.emplace<BiasPriorFactor>(B(window.front()), ImuBias(), params.bias_prior_gyro, params.bias_prior_accel);
  }

  LocalBundleAdjustmentSummary summary;
  for (std::size_t k = 0; k < window.size(); ++k) {
    const KeyFrame& kf = map.keyFrame(window[k]);
    const bool linked_to_window = k > 0;
    if (!linked_to_window && !before) continue;
    const KeyFrameId previous = linked_to_window ? window[k - 1] : *before;
    if (!kf.previous || *kf.previous != previous || !kf.preintegration) {
      throw Error("local inertial bundle adjustment", "",
                  "keyframe " + std::to_string(kf.id) + " is not the IMU successor of keyframe " + std::to_string(previous));
    }
    const ImuBias& linearization = map.keyFrame(previous).bias;
    if (kf.preintegration->biasChange(linearization) > params.reintegrate_bias_change) {
      kf.preintegration->reintegrate(linearization);
    }
    graph.emplace<ImuPreintegrationFactor>(std::vector<Key>{X(previous), V(previous), B(previous), X(kf.id), V(kf.id)},
                                           kf.preintegration);
    const PreintegrationParams& noise = kf.preintegration->params();
    graph.emplace<BiasRandomWalkFactor>(B(previous), B(kf.id), kf.preintegration->result().dt, noise.gyro_random_walk,
                                        noise.accel_random_walk);
    ++summary.inertial_factors;
  }
  if (params.plan_priors) {
    for (const KeyFrameId id : window) {
      const KeyFrame& kf = map.keyFrame(id);
      if (!kf.plan_prior) continue;
      graph.emplace<PlanPriorFactor>(X(id), kf.plan_prior->target, kf.plan_prior->normals, params.plan_prior_weights);
      ++summary.plan_priors;
    }
  }
  visual.addTo(graph, values);

  locks.beforeSolve();
  const OptimizationSummary solved = solve(graph, values, params.max_iterations);
  summary.keyframes_optimized = window.size() - (before ? 0 : 1);
  summary.keyframes_fixed = visual.fixedObservers().size() + 1;
  summary.points = visual.points().size();
  summary.observations = visual.observations();
  summary.initial_cost = solved.initial_cost;
  summary.final_cost = solved.final_cost;
  if (!locks.beforeWriteBack()) {
    summary.discarded = true;
    return summary;
  }
  std::map<KeyFrameId, SE3> moved;
  for (const KeyFrameId id : window) {
    if (!map.hasKeyFrame(id)) continue;
    KeyFrame& kf = map.keyFrame(id);
    moved.emplace(id, values.pose(X(id)) * kf.T_world_imu.inverse());
    kf.T_world_imu = values.pose(X(id));
    kf.velocity = values.velocity(V(id));
    kf.bias = values.bias(B(id));
  }
  summary.observations_removed = visual.writeBack(graph, values);
  if (unlocked && unlocked->after_write_back) unlocked->after_write_back(moved, visual.points());
  return summary;
}

}  // namespace mvp
