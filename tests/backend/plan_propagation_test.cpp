#include "backend/plan_propagation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"

namespace mvp {
namespace {

// Truth: 60 keyframes 0.5 m apart along the wall y = 0 at y = 2. The estimate drifts steadily away from
// the wall (5 mm and 0.001 rad per keyframe: 0.3 m across the wall at the end).
constexpr int kKeyframes = 60;
const Eigen::Vector3d kNormal = Eigen::Vector3d::UnitY();

SE3 truePose(int k) { return SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.5 * k, 2.0, 1.3)); }
SE3 driftedPose(int k) {
  const SE3 t = truePose(k);
  return SE3(rotationFromYaw(0.001 * k), t.translation() + Eigen::Vector3d(0.0, 0.005 * k, 0.0));
}
double across(const SE3& pose, int k) { return std::abs(pose.translation().y() - truePose(k).translation().y()); }

PropagationProblem problem(const std::vector<int>& previous) {
  PropagationProblem p;
  for (int k = 0; k < kKeyframes; ++k) p.poses.push_back(driftedPose(k));
  for (int k = 0; k + 2 < kKeyframes; ++k) p.covisibility.push_back({static_cast<std::size_t>(k), static_cast<std::size_t>(k + 2)});
  for (int k = 40; k <= 50; ++k) p.fresh.push_back({static_cast<std::size_t>(k), truePose(k), kNormal});
  for (int k : previous) p.previous.push_back({static_cast<std::size_t>(k), truePose(k), {kNormal}});
  return p;
}

TEST(PlanPropagation, SpreadsTheFreshTargetsBetweenTheAnchorAndTheNewestKeyframe) {
  PropagationParams params;
  params.backward_keyframes = 5;
  const PropagationProblem p = problem({8, 9, 10, 11, 12});
  const PropagationResult r = propagateCorrection(p, params);
  EXPECT_EQ(r.window_begin, 7u);  // anchor 12, five keyframes back: all five old priors inside
  EXPECT_EQ(r.same_axis_priors, 5);
  for (int k = 0; k < 7; ++k) EXPECT_LT((r.poses[k].translation() - p.poses[k].translation()).norm(), 1e-12);
  for (int k = 40; k <= 50; ++k) EXPECT_LT(across(r.poses[k], k), 0.03) << "fresh keyframe " << k;
  for (int k = 8; k <= 12; ++k) EXPECT_LT(across(r.poses[k], k), 0.03) << "old correction " << k;
  for (int k = 20; k < 40; ++k) EXPECT_LT(across(r.poses[k], k), 0.5 * across(p.poses[k], k)) << "between " << k;
  for (int k = 51; k < kKeyframes; ++k) EXPECT_LT(across(r.poses[k], k), 0.5 * across(p.poses[k], k)) << "after " << k;
}

TEST(PlanPropagation, ExtendsBackUntilEnoughSameAxisPriorsAreInside) {
  PropagationParams params;
  params.backward_keyframes = 5;
  // A perpendicular-wall correction at 14 does not count; the same-axis ones are at 3 and 12.
  PropagationProblem p = problem({3, 12});
  p.previous.push_back({14, truePose(14), {Eigen::Vector3d::UnitX()}});
  const PropagationResult r = propagateCorrection(p, params);
  EXPECT_EQ(r.window_begin, 2u);  // from 12 - 5 = 7 one more step back to include the one at 3
  EXPECT_EQ(r.same_axis_priors, 2);
}

TEST(PlanPropagation, WithoutEarlierCorrectionsTheWindowStartsBeforeTheFreshSpan) {
  PropagationParams params;
  params.backward_keyframes = 10;
  const PropagationResult r = propagateCorrection(problem({}), params);
  EXPECT_EQ(r.window_begin, 30u);
  EXPECT_EQ(r.same_axis_priors, 0);
  for (int k = 40; k <= 50; ++k) EXPECT_LT(across(r.poses[k], k), 0.03) << k;
}

// The initial pose was 0.3 m off across the wall and the estimate has not drifted since. Known to be off,
// it lets a first correction on an axis move the whole chain from the start, the first keyframe held at
// the plan anchor only as firmly as that pose is known; taken as exact, the start stays and the chain
// before the fresh span bends against a fixed keyframe.
TEST(PlanPropagation, AFirstCorrectionOnAnAxisMovesAnUncertainInitialPose) {
  PropagationParams params;
  params.backward_keyframes = 10;
  PropagationProblem p = problem({});
  for (int k = 0; k < kKeyframes; ++k) p.poses[k] = SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.3, 0.0)) * truePose(k);
  p.anchor = p.poses[0];
  const PropagationResult exact = propagateCorrection(p, params);
  EXPECT_EQ(exact.window_begin, 30u);
  EXPECT_GT(across(exact.poses[0], 0), 0.29);
  params.initial_sigma_m = 0.5;
  params.initial_sigma_yaw_rad = 0.0873;
  const PropagationResult uncertain = propagateCorrection(p, params);
  EXPECT_EQ(uncertain.window_begin, 0u);
  for (int k = 0; k < kKeyframes; ++k) EXPECT_LT(across(uncertain.poses[k], k), 0.03) << k;
}

// floor_4's failure in small: the fresh wall's face is drawn 0.75 deg askew of the earlier one's, and
// its keyframes, which also carry the earlier correction, are asked 0.3 m further across. Taken as they
// are, the two stiff directions hold the keyframes along the walls only by their tilt, and the
// disagreement slides the whole chain along them (the start held at 0.5 m); along one axis, it is split
// across the walls.
TEST(PlanPropagation, NearlyParallelWallsDoNotSlideTheMapAlongThem) {
  PropagationParams params;
  params.backward_keyframes = 20;  // the window reaches the start, held at 0.5 m
  params.initial_sigma_m = 0.5;
  params.initial_sigma_yaw_rad = 0.0175;
  PropagationProblem p = problem({40, 42, 44, 46, 48, 50});  // the room's other wall, seen by the same keyframes
  for (int k = 0; k < kKeyframes; ++k) p.poses[k] = truePose(k);
  p.anchor = p.poses[0];
  const double tilt = 0.75 * M_PI / 180.0;
  for (CorrectedTarget& t : p.fresh) {
    t.target = SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.3, 0.0)) * truePose(static_cast<int>(t.keyframe));
    t.wall_normal = Eigen::Vector3d(-std::sin(tilt), std::cos(tilt), 0.0);
  }
  const auto largestSlide = [&](const PropagationResult& r) {
    double slide = 0.0;
    for (int k = 0; k < kKeyframes; ++k) slide = std::max(slide, std::abs(r.poses[k].translation().x() - p.poses[k].translation().x()));
    return slide;
  };
  params.axis_snap_deg = 0.0;
  EXPECT_GT(largestSlide(propagateCorrection(p, params)), 1.0);
  params.axis_snap_deg = 5.0;
  const PropagationResult snapped = propagateCorrection(p, params);
  EXPECT_LT(largestSlide(snapped), 0.05);
  for (int k = 40; k <= 50; ++k) EXPECT_GT(snapped.poses[k].translation().y() - p.poses[k].translation().y(), 0.02) << k;
}

TEST(PlanPropagation, BadProblemsAreErrors) {
  PropagationProblem p = problem({});
  p.fresh.clear();
  EXPECT_THROW(propagateCorrection(p, PropagationParams{}), Error);
  p = problem({99});
  EXPECT_THROW(propagateCorrection(p, PropagationParams{}), Error);
}

}  // namespace
}  // namespace mvp
