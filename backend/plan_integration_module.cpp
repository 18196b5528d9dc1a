// Pipeline module `plan_integration` (paper Sec. III-D): folds every committed wall-to-plan association
// into the SLAM's estimate as a bounded, persistent correction.
//
// It follows the SLAM's map through the keyframe map views (every keyframe's pose, the new keyframe's
// covisible neighbours, the anchor T_plan_world once fixed) and reads the wall module's confirmed walls
// (topic walls). Each wall not yet matched is put in the plan frame through the anchor and associated
// with the plan's faces (floorplan/association.hpp: drift-aware gate, score, rejection cascade; the
// travelled length from the keyframe path). An accepted match is committed:
//   Step 1, alignToPlan: the local 4-DoF mini-graph gives corrected targets for the wall's observers;
//   Step 2, propagateCorrection: the targets, with every earlier correction as a prior, over the adaptive
//           window; the moved keyframes go back to the SLAM (topic plan_correction), which moves its
//           keyframes, velocities and points (frontend/slam/plan_correction.hpp);
//   Step 3: the targets and their wall normals travel with the correction and stay in the SLAM's
//           keyframes as priors of its later inertial BAs.
// The plan face goes to the wall module (topic wall_matches) for walls.json. Nothing happens without a
// plan file in the dataset (reported as `plan: missing`), before the SLAM has anchored its map to the
// plan, before its scale is settled (the first correction only: corrections hold the scale), or on a
// map started after the anchored one (its frame is not the plan's).
//
// Keys: plan (file in the dataset folder, default floorplan.png), association {..}
// (association_params.hpp), mini_graph {..}, propagation {..} (plan_mini_graph.hpp,
// plan_propagation.hpp), propagate (false: Step 1's targets are written back alone; the no_propagation
// ablation), min_observers (keyframes that measured a wall before it is associated), min_overlap (the
// accepted face must hold at least this fraction of the detected extent), max_turn_deg (a match whose
// Step 1 turns a keyframe more than this, or moves it farther than the association's gate, is not
// committed; the first may turn by 3 sigmas of the initial pose's yaw, when that is more),
// initial_pose_sigma {xy_m, yaw_deg} (how far init_pose.tum may be off, default 0: exact; Steps 1 and 2
// then hold the first keyframe only that firmly and spread a first correction on an axis from the start),
// max_disagreement_m (nor one whose targets Step 2, holding the earlier corrections, leaves
// farther than this across their wall), plan_tolerance_m {exterior, interior, column} (how far a face
// may be built off its planned line: the sigma of Step 1's alignment edge across the wall),
// heading_alignment {enabled, min_wall_length_m, sigma_deg} (with an uncertain initial yaw: until the
// first correction the map is turned about its first keyframe by the yaw that brings the detected walls
// onto the plan's directions, floorplan/heading_alignment.hpp, after which the start's yaw counts as known
// to sigma_deg; the first correction carries that turn).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <spdlog/spdlog.h>

#include "backend/plan_mini_graph.hpp"
#include "backend/plan_propagation.hpp"
#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"
#include "core/median.hpp"
#include "core/pipeline/messages.hpp"
#include "core/pipeline/module.hpp"
#include "core/pipeline/plan_correction_deltas.hpp"
#include "floorplan/association.hpp"
#include "floorplan/drift_tracker.hpp"
#include "floorplan/floor_plan_loader.hpp"
#include "floorplan/heading_alignment.hpp"

namespace mvp {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

Eigen::Vector3d horizontal(const Eigen::Vector2d& v) { return {v.x(), v.y(), 0.0}; }

class PlanIntegrationModule : public Module {
 public:
  void configure(const ConfigNode& params) override {
    plan_file_ = params.get<std::string>("plan", "floorplan.png");
    if (plan_file_.empty() || std::filesystem::path(plan_file_).is_absolute()) {
      params.fail("plan", "must be a file name in the dataset folder, got '" + plan_file_ + "'");
    }
    association_ = AssociationParams::fromConfig(params.child("association", true));
    mini_graph_ = MiniGraphParams::fromConfig(params.child("mini_graph", true));
    propagation_ = PropagationParams::fromConfig(params.child("propagation", true));
    mini_graph_.parallel_dot = propagation_.parallel_dot;
    const ConfigNode initial = params.child("initial_pose_sigma", true);
    propagation_.initial_sigma_m = initial.getInRange<double>("xy_m", 0.0, 0.0, 100.0);
    initial_sigma_yaw_rad_ = initial.getInRange<double>("yaw_deg", 0.0, 0.0, 90.0) * M_PI / 180.0;
    propagation_.initial_sigma_yaw_rad = initial_sigma_yaw_rad_;
    propagate_ = params.get<bool>("propagate", true);
    min_observers_ = params.getInRange<int>("min_observers", 3, 1, 100000);
    max_turn_deg_ = params.getInRange<double>("max_turn_deg", 2.0, 0.0, 180.0);
    min_overlap_ = params.getInRange<double>("min_overlap", 0.5, 0.0, 1.0);
    max_disagreement_m_ = params.getInRange<double>("max_disagreement_m", 0.1, 0.0, 100.0);
    const ConfigNode tolerance = params.child("plan_tolerance_m", true);
    for (const WallClass wall_class : {WallClass::Exterior, WallClass::Interior, WallClass::Column}) {
      double& value = plan_tolerance_m_[static_cast<int>(wall_class)];
      value = tolerance.getInRange<double>(toString(wall_class), value, 1e-6, 10.0);
    }
    drift_ = DriftTracker(association_.parallel_dot, association_.initial_length_m);
    const ConfigNode heading = params.child("heading_alignment", true);
    heading_alignment_ = heading.get<bool>("enabled", true) && propagation_.initial_sigma_yaw_rad > 0.0;
    heading_params_.max_offset_rad = 3.0 * propagation_.initial_sigma_yaw_rad;
    heading_params_.min_wall_length_m = heading.getInRange<double>("min_wall_length_m", heading_params_.min_wall_length_m, 0.0, 1000.0);
    heading_sigma_rad_ = heading.getInRange<double>("sigma_deg", 1.0, 0.01, 90.0) * M_PI / 180.0;
  }

  std::vector<PortSpec> inputs() const override { return {port<MapViewMessage>("map_view"), port<WallsMessage>("walls")}; }
  std::vector<PortSpec> outputs() const override {
    return {port<PlanCorrectionMessage>("plan_correction"), port<WallMatchMessage>("wall_matches")};
  }

  void start(const RunContext& context) override {
    const std::filesystem::path path = std::filesystem::path(context.dataset_dir) / plan_file_;
    if (!std::filesystem::exists(path)) {
      spdlog::warn("plan_integration: no plan {} in the dataset: the run goes without the plan", path.string());
      return;
    }
    const std::vector<WallFace> faces = loadFloorPlan(path.string()).faces;
    associator_.emplace(association_, faces);
    cavity_faces_ = faces.size() - associator_->faces().size();
  }

  void process(const std::string& topic, const MessagePtr& message, Emitter& out) override {
    const auto started = Clock::now();
    if (topic == "map_view") {
      follow(static_cast<const MapViewMessage&>(*message));
    } else {
      associate(static_cast<const WallsMessage&>(*message), out);
    }
    time_s_ += secondsSince(started);
  }

  nlohmann::json report() const override {
    nlohmann::json outcomes = nlohmann::json::object();
    for (const auto& [outcome, count] : outcomes_) outcomes[outcome] = count;
    return {{"plan", associator_ ? plan_file_ : std::string("missing")},
            {"plan_faces", associator_ ? associator_->faces().size() : 0},
            {"cavity_faces", cavity_faces_},
            {"walls_before_anchor", walls_before_anchor_},
            {"walls_before_scale_settled", walls_before_scale_settled_},
            {"associations", outcomes},
            {"committed", committed_.size()},
            {"corrections", corrections_},
            {"keyframes_moved", keyframes_moved_},
            {"max_correction_m", max_shift_m_},
            {"merge_seams", seams_.size()},
            {"initial_heading_deg", heading_deg_ ? nlohmann::json(*heading_deg_) : nlohmann::json()},
            {"propagate", propagate_},
            {"time_s", time_s_},
            {"association_time_s", associationTimes()}};
  }

 private:
  void follow(const MapViewMessage& view) {
    if (!view.keyframe) return;
    // A new map that is not inertial yet may still be merged back into this one (inertial map merging).
    if (map_ && view.map != *map_ && !view.inertial) return;
    if (!map_ || view.map != *map_) {
      map_ = view.map;  // a new map: its own frame, nothing of the old one carries over
      covisibility_.clear();
      stored_.clear();
      committed_.clear();
      drift_ = DriftTracker(association_.parallel_dot, association_.initial_length_m);
      last_position_.reset();
      anchor_pose_.reset();
      heading_ = SE3();
      early_walls_.clear();
      propagation_.initial_sigma_yaw_rad = initial_sigma_yaw_rad_;
      known_.clear();
      seams_.clear();
    }
    if (view.plan_corrections_received > sent_.size()) {
      throw Error(name(), "map_view", "the SLAM received more plan corrections than this module sent");
    }
    if (sent_.empty()) {  // after the first correction the frame stays
      view_anchor_ = view.T_plan_world;
      anchor_ = view_anchor_ ? std::optional<SE3>(heading_ * *view_anchor_) : std::nullopt;
    }
    scale_settled_ = view.scale_settled;
    poses_.clear();
    std::vector<std::uint64_t> ids;
    // Keyframes that appear other than as a view's new keyframe came with a merged map: the first of
    // them follows the merge seam.
    const bool first_view = known_.empty();
    std::optional<std::uint64_t> merged;
    for (const auto& [id, pose] : view.keyframe_poses) {
      poses_[id] = pose;
      ids.push_back(id);
      if (known_.insert(id).second && !first_view && id != *view.keyframe && !merged) merged = id;
    }
    if (merged) seams_.insert(*merged);
    // Threaded, the view may have been made before the SLAM applied our latest corrections.
    for (std::size_t k = view.plan_corrections_received; k < sent_.size(); ++k) {
      for (const auto& [id, delta] : keyframeDeltas(*sent_[k], ids)) poses_[id] = delta * poses_[id];
    }
    for (const std::uint64_t other : view.covisible) covisibility_.insert(std::minmax(other, *view.keyframe));
    const Eigen::Vector3d position = view.T_world_keyframe.translation();
    if (last_position_) drift_.addTravel((position - *last_position_).head<2>().norm());
    last_position_ = position;
  }

  void associate(const WallsMessage& walls, Emitter& out) {
    if (!associator_ || !map_ || walls.map != *map_) return;
    if (!anchor_) {
      walls_before_anchor_ += walls.walls.size();
      return;
    }
    // The first correction waits for the SLAM's last rescaling: the plan then holds the map's scale.
    if (sent_.empty() && !scale_settled_) {
      walls_before_scale_settled_ += walls.walls.size();
      return;
    }
    if (sent_.empty() && heading_alignment_) alignInitialHeading(walls);
    for (const ConfirmedWall& wall : walls.walls) {
      if (committed_.count(wall.id) || static_cast<int>(wall.measurements.size()) < min_observers_) continue;
      const DetectedWall detected = inPlanFrame(wall);
      const AssociationResult result = associator_->associate(detected, drift_.lengthSince(detected.normal));
      ++outcomes_[toString(result.outcome)];
      if (!result.accepted()) continue;
      if (result.candidates.front().overlap < min_overlap_) {
        ++outcomes_["overlap_too_small"];
        continue;
      }
      const WallFace& face = associator_->faces()[*result.face_index];
      const auto started = Clock::now();
      const bool committed = commit(wall, detected, face, result.gate_m, walls.t, out);
      association_times_s_.push_back(secondsSince(started));
      if (committed) {
        committed_.insert(wall.id);
        if (face.wall_class == WallClass::Exterior) drift_.acceptExterior(face.normal);
        emitMatch(wall.id, face, walls.t, out);
      }
    }
  }

  // Before the first correction, with the initial yaw uncertain: the map turned about its first keyframe
  // by the yaw the walls measured so far give against the plan's directions (re-estimated as walls come;
  // a message brings the walls a keyframe refitted, so each wall's latest direction is kept; the last
  // turn found stays until a new one is).
  void alignInitialHeading(const WallsMessage& walls) {
    for (const ConfirmedWall& wall : walls.walls) {
      if (static_cast<int>(wall.measurements.size()) < min_observers_) continue;
      const Eigen::Vector2d normal = (view_anchor_->rotation() * wall.normal).head<2>().normalized();
      early_walls_[wall.id] = {normal, (wall.p1 - wall.p0).norm()};
    }
    std::vector<WallDirection> directions;
    for (const auto& [id, direction] : early_walls_) directions.push_back(direction);
    const std::optional<HeadingAlignment> aligned = alignHeading(associator_->faces(), directions, heading_params_);
    if (!aligned || poses_.empty()) {
      spdlog::trace("plan integration: no initial heading from {} walls", directions.size());
      return;
    }
    const Eigen::Vector3d centre = *view_anchor_ * poses_.begin()->second.translation();
    const SE3 turn(Eigen::AngleAxisd(aligned->offset_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero());
    heading_ = SE3(Eigen::Matrix3d::Identity(), centre) * turn * SE3(Eigen::Matrix3d::Identity(), -centre);
    anchor_ = heading_ * *view_anchor_;
    heading_deg_ = aligned->offset_rad * 180.0 / M_PI;
    // The walls now know the start's yaw better than init_pose.tum: Steps 1 and 2 hold it that firmly.
    propagation_.initial_sigma_yaw_rad = std::min(initial_sigma_yaw_rad_, heading_sigma_rad_);
    spdlog::debug("plan integration: initial heading turned by {:.2f} deg ({} walls, {:.1f} m, {:.0f} % agreeing)", *heading_deg_,
                  directions.size(), aligned->wall_length_m, 100.0 * aligned->agreement);
  }

  DetectedWall inPlanFrame(const ConfirmedWall& wall) const {
    const auto toPlan = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d((*anchor_ * horizontal(p)).head<2>()); };
    DetectedWall detected;
    detected.id = wall.id;
    detected.p0 = toPlan(wall.p0);
    detected.p1 = toPlan(wall.p1);
    detected.normal = (anchor_->rotation() * wall.normal).head<2>().normalized();
    return detected;
  }

  // Steps 1 and 2 for one accepted match; false when the wall's observers are no longer in the map.
  bool commit(const ConfirmedWall& wall, const DetectedWall& detected, const WallFace& face, double gate_m, double t,
              Emitter& out) {
    std::vector<std::uint64_t> ids;
    std::map<std::uint64_t, std::size_t> index;
    MiniGraphProblem problem;
    for (const auto& [id, pose] : poses_) {
      index[id] = ids.size();
      ids.push_back(id);
      problem.poses.push_back(*anchor_ * pose);
    }
    for (const WallMeasurementView& m : wall.measurements) {
      const auto it = index.find(m.keyframe);
      if (it != index.end()) problem.observations.push_back({it->second, m.normal_body, m.distance_body});
    }
    if (problem.observations.empty()) return false;
    for (const auto& [a, b] : covisibility_) {
      if (index.count(a) && index.count(b)) problem.covisibility.emplace_back(index[a], index[b]);
    }
    problem.detected_centre = horizontal(0.5 * (detected.p0 + detected.p1));
    problem.detected = VerticalPlane::throughPoint(horizontal(detected.normal), problem.detected_centre);
    problem.plan = VerticalPlane::throughPoint(horizontal(face.normal), horizontal(face.p0));
    problem.detected_length_m = std::max((detected.p1 - detected.p0).norm(), 0.1);
    problem.plan_tolerance_m = plan_tolerance_m_[static_cast<int>(face.wall_class)];
    problem.earlier_correction = !stored_.empty();
    problem.initial_sigma_m = propagation_.initial_sigma_m;
    problem.initial_sigma_yaw_rad = propagation_.initial_sigma_yaw_rad;
    for (const auto& [id, stored] : stored_) {
      if (index.count(id)) problem.corrected.push_back({index[id], stored.wall_normals});
    }
    for (const std::uint64_t id : seams_) {
      if (index.count(id)) problem.seams.insert(index[id]);
    }
    const MiniGraphResult aligned = alignToPlan(problem, mini_graph_);
    spdlog::trace("plan integration: wall {} at ({:.2f} {:.2f})-({:.2f} {:.2f}) n ({:.2f} {:.2f}), face {} ({:.2f} {:.2f})-({:.2f} {:.2f}) n ({:.2f} {:.2f})",
                  wall.id, detected.p0.x(), detected.p0.y(), detected.p1.x(), detected.p1.y(), detected.normal.x(), detected.normal.y(),
                  face.id, face.p0.x(), face.p0.y(), face.p1.x(), face.p1.y(), face.normal.x(), face.normal.y());
    spdlog::trace("  cost {:.3g} -> {:.3g}, detected az {:.3f} d {:.3f} -> az {:.3f} d {:.3f}, plan az {:.3f} d {:.3f}", aligned.initial_cost, aligned.final_cost,
                  problem.detected.azimuth, problem.detected.distance, aligned.detected.azimuth, aligned.detected.distance, problem.plan.azimuth, problem.plan.distance);
    const TargetMove move = largestMove(aligned, problem.poses);
    spdlog::trace("  Step 1 moves its targets by up to {:.3f} m and {:.2f} deg (gate {:.2f} m)", move.shift_m, move.turn_rad * 180.0 / M_PI, gate_m);
    if (!bounded(move, gate_m)) {
      ++outcomes_["correction_too_large"];
      return false;
    }

    std::vector<SE3> corrected = problem.poses;
    std::vector<std::size_t> moved;  // indices written back, in order
    if (propagate_) {
      if (!anchor_pose_) anchor_pose_ = problem.poses.front();
      PropagationProblem propagation{problem.poses, problem.covisibility, aligned.targets, {}, aligned.relative,
                                     anchor_pose_, problem.seams};
      for (const auto& [id, stored] : stored_) {
        if (index.count(id)) propagation.previous.push_back({index[id], stored.target, stored.wall_normals});
      }
      const PropagationResult propagated = propagateCorrection(propagation, propagation_);
      if (contradicted(aligned, propagated.poses)) {
        ++outcomes_["contradicts_earlier_corrections"];
        return false;
      }
      corrected = propagated.poses;
      for (std::size_t k = propagated.window_begin; k < ids.size(); ++k) moved.push_back(k);
    } else {
      for (const CorrectedTarget& target : aligned.targets) {
        corrected[target.keyframe] = target.target;
        moved.push_back(target.keyframe);
      }
    }

    auto correction = std::make_shared<PlanCorrectionMessage>();
    correction->t = t;
    correction->map = *map_;
    correction->T_plan_world = *anchor_;
    const SE3 T_world_plan = anchor_->inverse();
    double shift_m = 0.0;
    for (const std::size_t k : moved) {
      correction->keyframes.push_back({ids[k], poses_[ids[k]], T_world_plan * corrected[k]});
      shift_m = std::max(shift_m, (corrected[k].translation() - problem.poses[k].translation()).norm());
    }
    max_shift_m_ = std::max(max_shift_m_, shift_m);
    std::set<std::uint64_t> fresh;
    for (const CorrectedTarget& target : aligned.targets) {
      const std::uint64_t id = ids[target.keyframe];
      fresh.insert(id);
      // The SLAM's prior holds the keyframe where it is written back: at Step 1's target, away from the
      // propagated state, every later local BA would pull these keyframes off their IMU-consistent chain
      // (floor_1: the odometry's scale 2.5 % long for 40 s after one match). Step 2's own store keeps
      // Step 1's target, the plan's word for the next propagations.
      correction->priors.push_back({id, T_world_plan * corrected[target.keyframe], {T_world_plan.rotation() * target.wall_normal},
                                    face.wall_class == WallClass::Exterior});
      StoredCorrection& stored = stored_[id];  // its `keyframe` index is set when it is used
      stored.target = target.target;
      stored.wall_normals = mergeWallNormals(stored.wall_normals, {target.wall_normal}, propagation_.parallel_dot);
    }
    for (const auto& [id, delta] : keyframeDeltas(*correction, ids)) {
      poses_[id] = delta * poses_[id];
      // Earlier corrections move with their keyframes, as the SLAM moves their priors (targets in the plan frame).
      const auto earlier = stored_.find(id);
      if (earlier != stored_.end() && !fresh.count(id)) {
        earlier->second.target = *anchor_ * delta * T_world_plan * earlier->second.target;
      }
    }
    ++corrections_;
    keyframes_moved_ += correction->keyframes.size();
    spdlog::debug("plan integration at {:.3f}: wall {} -> face {} ({}), {} targets, {} keyframes moved by up to {:.3f} m", t,
                  wall.id, face.id, toString(face.wall_class), aligned.targets.size(), correction->keyframes.size(), shift_m);
    sent_.push_back(correction);
    out.emit("plan_correction", correction);
    return true;
  }

  // Steps 1 and 2 (and the guards) per accepted association, committed or not: the online cost.
  nlohmann::json associationTimes() const {
    if (association_times_s_.empty()) return {{"count", 0}, {"median", nullptr}, {"max", nullptr}};
    return {{"count", association_times_s_.size()},
            {"median", upperMedian(association_times_s_)},
            {"max", *std::max_element(association_times_s_.begin(), association_times_s_.end())}};
  }

  struct TargetMove {
    double shift_m = 0.0, turn_rad = 0.0;
  };

  // A match moves its observers at most by what the association's gate allowed and turns them by at most
  // max_turn_deg: a bigger correction means the match is wrong (on floor_2-2025-05-05 a 0.43 m plan face
  // 3.6 deg off its wall turned the map and sent it 3 m off), and the paper's corrections are bounded.
  // The first correction may also turn the map by what the initial pose's yaw may be off (3 sigmas).
  bool bounded(const TargetMove& move, double gate_m) const {
    const double max_turn = stored_.empty() ? std::max(max_turn_deg_ * M_PI / 180.0, 3.0 * propagation_.initial_sigma_yaw_rad)
                                            : max_turn_deg_ * M_PI / 180.0;
    return move.shift_m <= gate_m && move.turn_rad <= max_turn;
  }

  // The farthest and the most any of Step 1's targets moves and turns its keyframe.
  static TargetMove largestMove(const MiniGraphResult& aligned, const std::vector<SE3>& poses) {
    TargetMove move;
    for (const CorrectedTarget& target : aligned.targets) {
      const SE3& before = poses[target.keyframe];
      move.shift_m = std::max(move.shift_m, (target.target.translation() - before.translation()).norm());
      move.turn_rad = std::max(move.turn_rad, std::abs(std::remainder(yawOf(target.target.quaternion()) - yawOf(before.quaternion()), 2 * M_PI)));
    }
    return move;
  }

  // Step 2 could not bring a fresh target within max_disagreement_m of where Step 1 put it across its
  // wall: the earlier corrections (right matches, by then) hold the map elsewhere, so this match is wrong.
  bool contradicted(const MiniGraphResult& aligned, const std::vector<SE3>& propagated) const {
    for (const CorrectedTarget& target : aligned.targets) {
      const double miss = target.wall_normal.dot(propagated[target.keyframe].translation() - target.target.translation());
      if (std::abs(miss) > max_disagreement_m_) return true;
    }
    return false;
  }

  void emitMatch(int wall, const WallFace& face, double t, Emitter& out) const {
    auto match = std::make_shared<WallMatchMessage>();
    match->t = t;
    match->wall = wall;
    match->p0 = face.p0;
    match->p1 = face.p1;
    match->normal = face.normal;
    match->wall_class = toString(face.wall_class);
    out.emit("wall_matches", match);
  }

  std::string plan_file_;
  AssociationParams association_;
  MiniGraphParams mini_graph_;
  PropagationParams propagation_;
  bool propagate_ = true;
  int min_observers_ = 3;
  double max_turn_deg_ = 2.0;
  double min_overlap_ = 0.5;
  double max_disagreement_m_ = 0.1;
  // How far a face may be built off its planned line, by class (exterior, interior, column).
  std::array<double, 3> plan_tolerance_m_{0.02, 0.04, 0.04};

  std::optional<WallAssociator> associator_;
  std::size_t cavity_faces_ = 0;  // plan faces looking into a cavity, no candidates
  std::optional<std::uint64_t> map_;
  std::optional<SE3> anchor_;       // T_plan_world of map_: the view's, turned by heading_ until the first correction
  std::optional<SE3> view_anchor_;  // the SLAM's T_plan_world, as the last view gave it
  SE3 heading_;                     // the initial heading's turn about the first keyframe (plan frame)
  bool heading_alignment_ = false;
  HeadingAlignmentParams heading_params_;
  std::optional<double> heading_deg_;
  double initial_sigma_yaw_rad_ = 0.0;  // initial_pose_sigma.yaw_deg
  double heading_sigma_rad_ = 0.0;      // how well the heading alignment knows the start's yaw
  std::map<int, WallDirection> early_walls_;  // confirmed walls before the first correction (plan frame, unturned)
  std::optional<SE3> anchor_pose_;  // the map's first keyframe (plan frame) at the first correction
  std::set<std::uint64_t> known_;   // keyframes seen in this map's views
  std::set<std::uint64_t> seams_;   // first keyframes after a map merge
  std::map<std::uint64_t, SE3> poses_;  // keyframe -> T_world_imu, as last published and corrected since
  std::set<std::pair<std::uint64_t, std::uint64_t>> covisibility_;
  std::map<std::uint64_t, StoredCorrection> stored_;  // keyframe -> its correction (plan frame; index refreshed per use)
  std::set<int> committed_;  // wall ids already matched
  std::vector<std::shared_ptr<const PlanCorrectionMessage>> sent_;  // every correction, in order
  DriftTracker drift_;
  std::optional<Eigen::Vector3d> last_position_;

  std::map<std::string, std::size_t> outcomes_;
  std::size_t walls_before_anchor_ = 0, walls_before_scale_settled_ = 0, corrections_ = 0, keyframes_moved_ = 0;
  bool scale_settled_ = false;
  double max_shift_m_ = 0.0, time_s_ = 0.0;
  std::vector<double> association_times_s_;
};

}  // namespace

MVP_REGISTER_MODULE(PlanIntegrationModule, "plan_integration");

}  // namespace mvp
