#include "frontend/matching/two_view_matcher.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct TwoViews {
  Rig rig = test::syntheticRig();
  SE3 T_world_a;
  SE3 T_world_b;
  test::SyntheticCameraView a;
  test::SyntheticCameraView b;

  SE3 T_b_a() const {
    const SE3& T_imu_cam = rig.camera(0).T_imu_cam;
    return (T_world_b * T_imu_cam).inverse() * (T_world_a * T_imu_cam);
  }
};

// cam0 of two rig frames turned by `turn_deg` about the body z axis and about 15 cm apart.
TwoViews makeViews(double turn_deg, std::uint32_t seed, double pixel_sigma = 0.5) {
  TwoViews v;
  v.T_world_a = SE3(so3::exp(Eigen::Vector3d(0.05, 0.1, -0.2)), Eigen::Vector3d(0, 0, 1.4));
  v.T_world_b = v.T_world_a * SE3(so3::exp(Eigen::Vector3d(0, 0, turn_deg * kDeg)), Eigen::Vector3d(0.15, 0.03, 0.02));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> inc(0.0, 95.0 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(2.0, 10.0);
  std::vector<Eigen::Vector3d> points;
  std::vector<cv::Mat> descriptors;
  for (int i = 0; i < 400; ++i) {
    points.push_back(test::pointInView(v.rig, 0, v.T_world_a, inc(rng), az(rng), depth(rng)));
    descriptors.emplace_back(1, 32, CV_8UC1);
    test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
  }
  test::ViewOptions options;
  options.max_level = 0;  // initialization matches within a level
  options.pixel_sigma = pixel_sigma;
  v.a = test::observe(v.rig, 0, v.T_world_a, points, descriptors, rng, options);
  v.b = test::observe(v.rig, 0, v.T_world_b, points, descriptors, rng, options);
  return v;
}

struct Score {
  int correct = 0;
  int matches = 0;
  int possible = 0;
};

Score score(const TwoViews& v, const std::vector<BearingMatch>& matches, const std::string& name) {
  Score s;
  s.matches = static_cast<int>(matches.size());
  for (const BearingMatch& m : matches) {
    const int point = v.a.truth[static_cast<std::size_t>(m.a)];
    s.correct += point >= 0 && point == v.b.truth[static_cast<std::size_t>(m.b)];
  }
  for (const int point : v.a.truth) {
    s.possible += point >= 0 && std::find(v.b.truth.begin(), v.b.truth.end(), point) != v.b.truth.end();
  }
  ::testing::Test::RecordProperty(name + "_recall", std::to_string(static_cast<double>(s.correct) / s.possible));
  ::testing::Test::RecordProperty(name + "_precision", std::to_string(static_cast<double>(s.correct) / s.matches));
  return s;
}

TEST(WindowMatcher, MatchesAcrossAGyroPredictedTurnThatDefeatsTheUnrotatedWindow) {
  const TwoViews v = makeViews(40.0, 1);
  const Eigen::Matrix3d R_b_a = v.T_b_a().rotation();
  const Score with_gyro = score(v, matchInWindow(v.a.features, v.b.features, *v.rig.camera(0).model, R_b_a, {}), "gyro");
  ASSERT_GT(with_gyro.possible, 300);
  EXPECT_GT(with_gyro.correct, with_gyro.possible * 9 / 10);
  EXPECT_GE(with_gyro.correct, with_gyro.matches * 99 / 100);
  // Without the rotation most keypoints land far outside the 100 px window.
  const Score without = score(v, matchInWindow(v.a.features, v.b.features, *v.rig.camera(0).model,
                                               Eigen::Matrix3d::Identity(), {}), "no_gyro");
  EXPECT_LT(without.correct, with_gyro.correct / 2);
}

TEST(EpipolarAngle, IsZeroForTrueCorrespondencesAndGrowsOffThePlane) {
  const TwoViews v = makeViews(10.0, 2, 0.0);
  const SE3 T_b_a = v.T_b_a();
  for (std::size_t i = 0; i < v.a.truth.size(); ++i) {
    const auto j = std::find(v.b.truth.begin(), v.b.truth.end(), v.a.truth[i]);
    if (v.a.truth[i] < 0 || j == v.b.truth.end()) continue;
    const Eigen::Vector3d& f_b = v.b.features.bearings[static_cast<std::size_t>(j - v.b.truth.begin())];
    EXPECT_NEAR(epipolarAngle(v.a.features.bearings[i], f_b, T_b_a), 0.0, 1e-4);
    // Turned by 1 degree about the plane's in-plane direction, it leaves the plane by 1 degree.
    const Eigen::Vector3d normal = T_b_a.translation().cross(T_b_a.rotation() * v.a.features.bearings[i]).normalized();
    const Eigen::Vector3d off = Eigen::AngleAxisd(1.0 * kDeg, normal.cross(f_b).normalized()) * f_b;
    EXPECT_NEAR(epipolarAngle(v.a.features.bearings[i], off, T_b_a), 1.0 * kDeg, 1e-4);
  }
}

TEST(EpipolarMatcher, FindsCorrespondencesAlongTheEpipolarPlanesOfAKnownPose) {
  const TwoViews v = makeViews(10.0, 3);
  const Score s = score(v, matchAlongEpipolar(v.a.features, v.b.features, v.T_b_a(), {}), "epipolar");
  ASSERT_GT(s.possible, 300);
  EXPECT_GT(s.correct, s.possible * 9 / 10);
  EXPECT_GE(s.correct, s.matches * 98 / 100);
  // Keypoints marked as already mapped are not matched again.
  const std::vector<bool> all(v.a.features.size(), true);
  EXPECT_TRUE(matchAlongEpipolar(v.a.features, v.b.features, v.T_b_a(), {}, &all).empty());
}

TEST(TwoViewMatcherParams, ReadYaml) {
  const WindowMatcherParams w = WindowMatcherParams::fromConfig(Config::fromString("{window_px: 50}", "t").root());
  EXPECT_DOUBLE_EQ(w.window_px, 50.0);
  EXPECT_EQ(w.max_distance, 50);
  const EpipolarMatcherParams e = EpipolarMatcherParams::fromConfig(Config::fromString("{max_angle_deg: 1}", "t").root());
  EXPECT_DOUBLE_EQ(e.max_angle_deg, 1.0);
  EXPECT_THROW(EpipolarMatcherParams::fromConfig(Config::fromString("{level_window: -1}", "t").root()), Error);
}

}  // namespace
}  // namespace mvp
