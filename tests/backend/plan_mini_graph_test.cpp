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

MiniGraphProblem problem(bool earlier_correction) {
  MiniGraphProblem p;
  for (int k = 0; k < kKeyframes; ++k) p.poses.push_back(driftedPose(k));
  // Keyframes 20-35 saw the wall; each stored it in its own frame as it truly was.
  for (int k = 20; k <= 35; ++k) {
    const SE3 T = truePose(k);
    const Eigen::Vector3d n_w = kPlanWall.normal();
    p.observations.push_back({static_cast<std::size_t>(k), T.rotation().transpose() * n_w,
                              kPlanWall.distance - n_w.dot(T.translation())});
  }
  // The map's W_s: the wall as keyframe 28 places it through its drifted pose.
  const WallObservationOf& o = p.observations[8];
  const SE3& T = p.poses[o.keyframe];
  const Eigen::Vector3d n_w = T.rotation() * o.normal_body;
  p.detected = VerticalPlane::throughPoint(n_w, T.translation() + n_w * (-o.distance_body));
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
    EXPECT_NEAR(std::remainder(r.detected.azimuth - kPlanWall.azimuth, 2 * M_PI), 0.0, 0.002);
    EXPECT_NEAR(r.detected.distance, kPlanWall.distance, 0.005);
    for (const CorrectedTarget& t : r.targets) {
      const int k = static_cast<int>(t.keyframe);
      if (k < 20 || k > 35) continue;  // the observers
      EXPECT_LT(acrossWallError(t.target, k), 0.5 * acrossWallError(p.poses[t.keyframe], k)) << "keyframe " << k;
      EXPECT_LT(acrossWallError(t.target, k), 0.07) << "keyframe " << k << " earlier " << earlier;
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
}

}  // namespace
}  // namespace mvp
