#include "backend/plan_mini_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"

namespace mvp {
namespace {

// Truth: 40 keyframes walking along the wall y = 0 (facing +y) at y = 2, 0.5 m apart. The estimate has
// drifted before it reached the wall (1.7 deg of yaw and 0.25 m across it) and keeps drifting slowly along
// it (0.0005 rad per keyframe), as a visual-inertial estimate does.
constexpr int kKeyframes = 40;
const VerticalPlane kPlanWall{M_PI / 2, 0.0};

SE3 truePose(int k) { return SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.5 * k, 2.0, 1.3)); }
SE3 driftedPose(int k) {
  return applyCorrection(Pose4Dof{0.03 + 0.0005 * k, Eigen::Vector3d(0.2, 0.25, 0.0)}, truePose(k));
}

// Keyframes `first`..`last` saw the wall, each storing it in its own frame as it truly was; the map's W_s
// is the wall as the ninth of them places it through its estimated pose.
void observeWall(MiniGraphProblem& p, int first, int last) {
  p.observations.clear();
  for (int k = first; k <= last; ++k) {
    const SE3 T = truePose(k);
    const Eigen::Vector3d n_w = kPlanWall.normal();
    p.observations.push_back({static_cast<std::size_t>(k), T.rotation().transpose() * n_w,
                              kPlanWall.distance - n_w.dot(T.translation())});
  }
  const WallObservationOf& o = p.observations[8];
  const SE3& T = p.poses[o.keyframe];
  const Eigen::Vector3d n_w = T.rotation() * o.normal_body;
  p.detected_centre = T.translation() + n_w * o.distance_body;
  p.detected = VerticalPlane::throughPoint(n_w, p.detected_centre);
}

MiniGraphProblem problem(bool earlier_correction) {
  MiniGraphProblem p;
  for (int k = 0; k < kKeyframes; ++k) p.poses.push_back(driftedPose(k));
  observeWall(p, 20, 35);  // W_s through keyframe 28
  p.detected_length_m = 7.5;  // keyframes 20-35, 0.5 m apart
  p.plan_tolerance_m = 0.02;
  for (int k = 0; k + 2 < kKeyframes; ++k) p.covisibility.push_back({static_cast<std::size_t>(k), static_cast<std::size_t>(k + 2)});
  p.plan = kPlanWall;
  p.earlier_correction = earlier_correction;
  return p;
}

double acrossWallError(const SE3& estimate, int k) { return std::abs(estimate.translation().y() - truePose(k).translation().y()); }

TEST(PlanMiniGraph, AligningTheDetectedWallCorrectsItsObservers) {
  for (bool earlier : {false, true}) {
    const MiniGraphProblem p = problem(earlier);
    const MiniGraphResult r = alignToPlan(p, MiniGraphParams{});
    // Free: observers 20-35 and their covisibility neighbours 18-37.
    ASSERT_EQ(r.targets.size(), 20u) << "earlier " << earlier;
    EXPECT_EQ(r.targets.front().keyframe, 18u);
    // W_s lands within its angular accuracy (2 cm at each end of 7.5 m: 0.004 rad) and, where it lies,
    // within the plan tolerance of the face.
    EXPECT_NEAR(std::remainder(r.detected.azimuth - kPlanWall.azimuth, 2 * M_PI), 0.0, 0.004);
    const Eigen::Vector3d on_wall = p.detected_centre - r.detected.signedDistance(p.detected_centre) * r.detected.normal();
    EXPECT_NEAR(kPlanWall.signedDistance(on_wall), 0.0, 0.02);
    for (const CorrectedTarget& t : r.targets) {
      const int k = static_cast<int>(t.keyframe);
      if (k < 20 || k > 35) continue;  // the observers
      EXPECT_LT(acrossWallError(t.target, k), 0.5 * acrossWallError(p.poses[t.keyframe], k)) << "keyframe " << k;
      // The drift (1.7 deg, 0.25 m) is far beyond the drift model: the model is scaled up until the wall's
      // offset is three of its sigmas, which leaves a few cm at the far observers.
      EXPECT_LT(acrossWallError(t.target, k), 0.1) << "keyframe " << k << " earlier " << earlier;
      EXPECT_NEAR(yawOf(t.target.rotation()), 0.0, 0.01) << "keyframe " << k;
      EXPECT_LT((t.wall_normal - kPlanWall.normal()).norm(), 1e-12);
    }
  }
}

// One wall fixes yaw and the across-wall position only: along the wall and vertically the window keeps
// where the estimate had it (its shape), far from the origin too.
TEST(PlanMiniGraph, AlongTheWallAndVerticallyTheKeyframesStay) {
  MiniGraphProblem p = problem(false);
  const SE3 far(Eigen::Matrix3d::Identity(), Eigen::Vector3d(40.0, 30.0, 2.0));
  // A tilted body (roll and pitch of a hand-held rig), the world's yaw far from zero.
  const SE3 tilt(Eigen::Matrix3d(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.08, Eigen::Vector3d::UnitY())), Eigen::Vector3d::Zero());
  for (SE3& pose : p.poses) pose = far * pose * tilt;
  for (WallObservationOf& o : p.observations) o.normal_body = tilt.rotation().transpose() * o.normal_body;
  p.detected.distance += p.detected.normal().dot(far.translation());
  p.plan.distance += p.plan.normal().dot(far.translation());
  const MiniGraphResult r = alignToPlan(p, MiniGraphParams{});
  for (const CorrectedTarget& t : r.targets) {
    const Eigen::Vector3d shift = t.target.translation() - p.poses[t.keyframe].translation();
    EXPECT_LT(std::abs(shift.x()), 0.2) << "keyframe " << t.keyframe;
    EXPECT_LT(std::abs(shift.z()), 0.01) << "keyframe " << t.keyframe;
  }
}

// No drift at all, but the face was built 8 cm off its planned line (two of the interior tolerance's
// sigmas). The drift model allows about 6 cm over the 9 m from the first keyframe to the window, so the
// graph splits the offset between drift and tolerance instead of moving the keyframes the whole way.
TEST(PlanMiniGraph, AFaceBuiltOffItsLineWithinTheToleranceMovesTheKeyframesLittle) {
  MiniGraphProblem p = problem(false);
  for (int k = 0; k < kKeyframes; ++k) p.poses[k] = truePose(k);
  p.detected_centre = Eigen::Vector3d(14.0, 0.0, 1.3);
  p.detected = kPlanWall;
  p.plan = VerticalPlane{kPlanWall.azimuth, kPlanWall.distance + 0.08};
  p.plan_tolerance_m = 0.04;
  const MiniGraphResult r = alignToPlan(p, MiniGraphParams{});
  for (const CorrectedTarget& t : r.targets) {
    EXPECT_LT(acrossWallError(t.target, static_cast<int>(t.keyframe)), 0.065) << "keyframe " << t.keyframe;
  }
  // The same offset against the paper's rigid plan (1 mm) moves them farther.
  p.plan_tolerance_m = 1e-3;
  const MiniGraphResult rigid = alignToPlan(p, MiniGraphParams{});
  const int mid = 10;  // keyframe 28, mid-wall
  const int k = static_cast<int>(r.targets[mid].keyframe);
  EXPECT_GT(acrossWallError(rigid.targets[mid].target, k), acrossWallError(r.targets[mid].target, k) + 0.01);
}

// The initial pose was off by 5 deg and 0.5 m, and the estimate has not drifted since: the whole map is
// off rigidly. Keyframes 0-15 saw the wall, so the window holds the first keyframe. An exact anchor keeps
// that keyframe where it was and the graph can only bend the chain from it; one known to be off by 5 deg
// and 0.5 m lets the wall turn and shift the start with the rest.
TEST(PlanMiniGraph, AnInitialPoseKnownToBeOffLetsTheFirstWallTurnTheStartToo) {
  MiniGraphProblem p = problem(false);
  const Pose4Dof initial_error{0.087, Eigen::Vector3d(0.3, 0.4, 0.0)};
  for (int k = 0; k < kKeyframes; ++k) p.poses[k] = applyCorrection(initial_error, truePose(k));
  observeWall(p, 0, 15);
  const auto worstObserver = [&](const MiniGraphResult& r) {
    double worst = 0.0;
    for (const CorrectedTarget& t : r.targets) {
      if (t.keyframe <= 15) worst = std::max(worst, acrossWallError(t.target, static_cast<int>(t.keyframe)));
    }
    return worst;
  };
  const MiniGraphResult exact = alignToPlan(p, MiniGraphParams{});
  ASSERT_EQ(exact.targets.front().keyframe, 0u);
  EXPECT_LT((exact.targets.front().target.translation() - p.poses[0].translation()).norm(), 1e-9);  // fixed
  p.initial_sigma_m = 0.5;
  p.initial_sigma_yaw_rad = 0.0873;
  const MiniGraphResult uncertain = alignToPlan(p, MiniGraphParams{});
  EXPECT_LT(worstObserver(uncertain), 0.03);
  EXPECT_GT(worstObserver(exact), 0.1);
  for (const CorrectedTarget& t : uncertain.targets) {
    if (t.keyframe > 15) continue;  // the observers
    EXPECT_NEAR(yawOf(t.target.rotation()), 0.0, 0.005) << "keyframe " << t.keyframe;
  }
}

// Keyframe 17, just before the window (18-37), was placed by an earlier correction. Placed by a wall
// perpendicular to this one (normal x), it knows nothing of where the walk is across this wall: the
// window starts as loose as the chain from the first keyframe allows and the observers come onto the
// face. Placed by a parallel wall, it holds the window's start there, and the observers stay farther off.
TEST(PlanMiniGraph, OnlyAParallelWallsCorrectionHoldsTheWindowAcrossThisWall) {
  const auto meanObserverError = [](const MiniGraphResult& r) {
    double sum = 0.0;
    int count = 0;
    for (const CorrectedTarget& t : r.targets) {
      if (t.keyframe < 20 || t.keyframe > 35) continue;
      sum += acrossWallError(t.target, static_cast<int>(t.keyframe));
      ++count;
    }
    return sum / count;
  };
  // A drift the chain from the first keyframe explains (0.1 m across the wall), so the drift model is
  // not scaled up: what holds the window's start is the chain from the last keyframe placed across it.
  MiniGraphProblem p = problem(true);
  for (int k = 0; k < kKeyframes; ++k) {
    p.poses[k] = applyCorrection(Pose4Dof{0.002, Eigen::Vector3d(0.05, 0.1, 0.0)}, truePose(k));
  }
  observeWall(p, 20, 35);
  p.corrected = {{17, {Eigen::Vector3d::UnitX()}}};
  const double perpendicular = meanObserverError(alignToPlan(p, MiniGraphParams{}));
  p.corrected = {{17, {Eigen::Vector3d::UnitY()}}};
  const double parallel = meanObserverError(alignToPlan(p, MiniGraphParams{}));
  p.corrected.clear();
  const double none = meanObserverError(alignToPlan(p, MiniGraphParams{}));
  // (Any wall places yaw: the perpendicular one still holds the window's turn.)
  EXPECT_NEAR(perpendicular, none, 0.01);
  EXPECT_LT(perpendicular, 0.04);
  EXPECT_GT(parallel, perpendicular + 0.02);
}

TEST(PlanMiniGraph, TheWindowIsCappedToTheMostRecentKeyframes) {
  MiniGraphParams params;
  params.max_window = 8;
  const MiniGraphResult r = alignToPlan(problem(false), params);
  ASSERT_EQ(r.targets.size(), 8u);
  EXPECT_EQ(r.targets.back().keyframe, 37u);
  EXPECT_EQ(r.targets.front().keyframe, 30u);
}

TEST(PlanMiniGraph, BadProblemsAreErrors) {
  MiniGraphProblem p = problem(false);
  p.observations.clear();
  EXPECT_THROW(alignToPlan(p, MiniGraphParams{}), Error);
  p = problem(false);
  p.covisibility.push_back({0, 99});
  EXPECT_THROW(alignToPlan(p, MiniGraphParams{}), Error);
  p = problem(false);
  p.plan_tolerance_m = 0.0;
  EXPECT_THROW(alignToPlan(p, MiniGraphParams{}), Error);
  p = problem(false);
  p.detected_length_m = -1.0;
  EXPECT_THROW(alignToPlan(p, MiniGraphParams{}), Error);
}

}  // namespace
}  // namespace mvp
