#include "frontend/initialization/two_view_initializer.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Correspondences {
  std::vector<Eigen::Vector3d> a, b;
  std::vector<bool> outlier;
  std::vector<Eigen::Vector3d> points_a;  // ground truth, frame a
};

// Points up to 100 degrees off the axis of one fisheye camera, observed through its model with 0.5 px
// noise from two views `T_a_b` apart; a fraction `outliers` of the pairs gets a random second bearing.
Correspondences makeCorrespondences(const SE3& T_a_b, int count, double outliers, std::uint32_t seed) {
  const Rig rig = test::syntheticRig();
  const CameraModel& model = *rig.camera(0).model;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> inc(0.0, 100.0 * kDeg), az(-std::numbers::pi, std::numbers::pi),
      depth(2.0, 10.0), unit(0.0, 1.0), px(0.0, 800.0);
  std::normal_distribution<double> noise(0.0, 0.5);
  const auto observe = [&](const Eigen::Vector3d& p, Eigen::Vector3d* f) {
    Eigen::Vector2d uv;
    if (!model.project(p, &uv)) return false;
    return model.unproject(uv + Eigen::Vector2d(noise(rng), noise(rng)), f);
  };
  Correspondences c;
  const SE3 T_b_a = T_a_b.inverse();
  while (static_cast<int>(c.a.size()) < count) {
    const double i = inc(rng), z = az(rng);
    const Eigen::Vector3d p = depth(rng) * Eigen::Vector3d(std::sin(i) * std::cos(z), std::sin(i) * std::sin(z), std::cos(i));
    Eigen::Vector3d fa, fb;
    if (!observe(p, &fa) || !observe(T_b_a * p, &fb)) continue;
    const bool bad = unit(rng) < outliers;
    if (bad && !model.unproject(Eigen::Vector2d(px(rng), px(rng)), &fb)) continue;
    c.a.push_back(fa);
    c.b.push_back(fb);
    c.outlier.push_back(bad);
    c.points_a.push_back(p);
  }
  return c;
}

double angleDeg(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v)) / kDeg;
}

TEST(TwoViewInitializer, RecoversRotationAndTranslationDirectionDespiteTwentyPercentOutliers) {
  const SE3 T_a_b(so3::exp(Eigen::Vector3d(0.05, -0.15, 0.08)), Eigen::Vector3d(0.3, -0.05, 0.1));
  double worst_rotation = 0.0, worst_direction = 0.0;
  for (const std::uint32_t seed : {7u, 17u, 27u}) {
    const Correspondences c = makeCorrespondences(T_a_b, 500, 0.2, seed);
    const TwoViewResult r = initializeTwoView(c.a, c.b, {});
    ASSERT_TRUE(r.success) << r.failure;
    const double rotation_error =
        so3::log(Eigen::Matrix3d(r.T_a_b.rotation().transpose() * T_a_b.rotation())).norm() / kDeg;
    const double direction_error = angleDeg(r.T_a_b.translation(), T_a_b.translation());
    worst_rotation = std::max(worst_rotation, rotation_error);
    worst_direction = std::max(worst_direction, direction_error);
    EXPECT_LT(rotation_error, 0.1) << "seed " << seed;
    EXPECT_LT(direction_error, 1.0) << "seed " << seed;
    EXPECT_NEAR(r.T_a_b.translation().norm(), 1.0, 1e-12);  // the scale convention

    int kept = 0, inliers = 0, accepted_outliers = 0, outliers = 0;
    std::vector<double> depth_errors;
    const double scale = 1.0 / T_a_b.translation().norm();
    for (std::size_t i = 0; i < c.a.size(); ++i) {
      if (c.outlier[i]) {
        ++outliers;
        accepted_outliers += r.inliers[i];
        continue;
      }
      ++inliers;
      kept += r.inliers[i];
      if (r.triangulated[i]) {
        EXPECT_TRUE(r.inliers[i]);
        depth_errors.push_back(std::abs(r.points[i].norm() / (scale * c.points_a[i].norm()) - 1.0));
      }
    }
    EXPECT_GT(kept, inliers * 9 / 10);
    EXPECT_LE(accepted_outliers, outliers / 20);
    ASSERT_GT(depth_errors.size(), 250u);
    std::nth_element(depth_errors.begin(), depth_errors.begin() + depth_errors.size() / 2, depth_errors.end());
    EXPECT_LT(depth_errors[depth_errors.size() / 2], 0.05);  // median relative depth error (up to the scale)
    EXPECT_GT(r.median_parallax_deg, 1.0);
  }
  RecordProperty("worst_rotation_error_deg", std::to_string(worst_rotation));
  RecordProperty("worst_translation_direction_error_deg", std::to_string(worst_direction));
}

TEST(TwoViewInitializer, EveryMinimalSolverWorks) {
  const SE3 T_a_b(so3::exp(Eigen::Vector3d(0.0, 0.2, 0.0)), Eigen::Vector3d(-0.4, 0.0, 0.1));
  const Correspondences c = makeCorrespondences(T_a_b, 400, 0.1, 8);
  for (const char* solver : {"stewenius", "nister", "seven_point", "eight_point"}) {
    const Config config = Config::fromString(std::string("{solver: ") + solver + "}", "test");
    const TwoViewResult r = initializeTwoView(c.a, c.b, TwoViewInitializerParams::fromConfig(config.root()));
    ASSERT_TRUE(r.success) << solver << ": " << r.failure;
    EXPECT_LT(angleDeg(r.T_a_b.translation(), T_a_b.translation()), 1.0) << solver;
  }
}

TEST(TwoViewInitializer, RefusesARotationWithoutParallaxAndTooFewCorrespondences) {
  const SE3 pure_rotation(so3::exp(Eigen::Vector3d(0.0, 0.2, 0.1)), Eigen::Vector3d(1e-4, 0, 0));
  const Correspondences c = makeCorrespondences(pure_rotation, 200, 0.0, 9);
  const TwoViewResult r = initializeTwoView(c.a, c.b, {});
  EXPECT_FALSE(r.success);
  EXPECT_LT(r.triangulated_count, 50u) << r.failure;
  const std::vector<Eigen::Vector3d> few(c.a.begin(), c.a.begin() + 20);
  EXPECT_FALSE(initializeTwoView(few, few, {}).success);
  EXPECT_THROW(initializeTwoView(few, c.b, {}), Error);
}

TEST(TwoViewInitializer, TheGyroAidedVariantFitsTheTranslationUnderAKnownRotation) {
  // A turn of 35 degrees with 20 cm of translation, 30 % outliers: the gyro gives the rotation (with a
  // 0.2 degree bias error), two-point RANSAC the direction.
  const SE3 T_a_b(so3::exp(Eigen::Vector3d(0.02, 0.6, -0.05)), Eigen::Vector3d(0.15, 0.0, 0.12));
  const Correspondences c = makeCorrespondences(T_a_b, 400, 0.3, 11);
  const Eigen::Matrix3d gyro = T_a_b.rotation() * so3::exp(Eigen::Vector3d(0.0, 0.2 * kDeg, 0.0));
  const TwoViewResult r = initializeTwoViewWithRotation(c.a, c.b, gyro, {});
  ASSERT_TRUE(r.success) << r.failure;
  EXPECT_LT(angleDeg(r.T_a_b.translation(), T_a_b.translation()), 2.0);
  EXPECT_LT(so3::log(Eigen::Matrix3d(r.T_a_b.rotation().transpose() * T_a_b.rotation())).norm() / kDeg, 0.1);
  int accepted_outliers = 0, outliers = 0;
  for (std::size_t i = 0; i < c.a.size(); ++i) {
    outliers += c.outlier[i];
    accepted_outliers += c.outlier[i] && r.inliers[i];
  }
  EXPECT_LE(accepted_outliers, outliers / 20);
  // A turn without translation has nothing to triangulate, whichever rotation is given.
  const SE3 pure_rotation(T_a_b.rotation(), Eigen::Vector3d(1e-4, 0, 0));
  const Correspondences still = makeCorrespondences(pure_rotation, 200, 0.0, 12);
  EXPECT_FALSE(initializeTwoViewWithRotation(still.a, still.b, pure_rotation.rotation(), {}).success);
}

TEST(TwoViewInitializerParams, RejectsAnUnknownSolver) {
  EXPECT_THROW(TwoViewInitializerParams::fromConfig(Config::fromString("{solver: homography}", "t").root()), Error);
  const TwoViewInitializerParams p =
      TwoViewInitializerParams::fromConfig(Config::fromString("{min_parallax_deg: 2, max_iterations: 50}", "t").root());
  EXPECT_DOUBLE_EQ(p.min_parallax_deg, 2.0);
  EXPECT_EQ(p.max_iterations, 50);
}

}  // namespace
}  // namespace mvp
