#include "factors/reprojection_factor.hpp"

#include <gtest/gtest.h>

#include "backend/values.hpp"
#include "core/config/config.hpp"
#include "factors/reference/reprojection_autodiff.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

struct Scene {
  Rig rig = test::backToBackRig();
  SE3 body = test::bodyStateAt(1.0).T_world_body;
  Values values;
};

// A point seen by `camera` at `theta` off its optical axis, 4 m away.
Eigen::Vector3d pointSeenBy(const Scene& scene, std::size_t camera, double theta) {
  const Eigen::Vector3d p_cam = 4.0 * Eigen::Vector3d(std::sin(theta) * 0.6, std::sin(theta) * 0.8, std::cos(theta));
  return scene.body * (scene.rig.cameras[camera].T_imu_cam * p_cam);
}

Eigen::Vector2d pixelOf(const Scene& scene, std::size_t camera, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p_cam = (scene.body * scene.rig.cameras[camera].T_imu_cam).inverse() * p_world;
  Eigen::Vector2d uv;
  EXPECT_TRUE(scene.rig.cameras[camera].model->project(p_cam, &uv));
  return uv;
}

TEST(ReprojectionFactor, ZeroAtGroundTruthAndCorrectJacobiansInBothCamerasAndModes) {
  for (std::size_t camera : {0u, 1u}) {
    for (double theta : {0.3, 1.2, 1.65}) {  // 1.65 rad: beyond 90 degrees off-axis
      for (ReprojectionResidual mode : {ReprojectionResidual::kPixel, ReprojectionResidual::kBearing}) {
        Scene scene;
        const Eigen::Vector3d p = pointSeenBy(scene, camera, theta);
        scene.values.insertPose(X(0), scene.body);
        scene.values.insertPoint(L(0), p);
        const ReprojectionFactor factor(X(0), L(0), scene.rig.cameras[camera], pixelOf(scene, camera, p), 0.7, mode);
        EXPECT_LT(test::evaluateFactor(factor, scene.values).norm(), 1e-8) << camera << " " << theta;
        scene.values.setPoint(L(0), p + Eigen::Vector3d(0.05, -0.03, 0.04));
        EXPECT_GT(test::evaluateFactor(factor, scene.values).norm(), 0.1);
        EXPECT_CORRECT_FACTOR_JACOBIANS(factor, scene.values, 1e-6);
      }
    }
  }
}

TEST(ReprojectionFactor, BearingResidualIsWeightedLikePixelsNearTheMeasurement) {
  Scene scene;
  const Eigen::Vector3d p = pointSeenBy(scene, 0, 0.8);
  scene.values.insertPose(X(0), scene.body);
  scene.values.insertPoint(L(0), p + Eigen::Vector3d(0.002, 0.001, -0.001));
  const Eigen::Vector2d uv = pixelOf(scene, 0, p);
  const ReprojectionFactor pixel(X(0), L(0), scene.rig.cameras[0], uv, 1.0, ReprojectionResidual::kPixel);
  const ReprojectionFactor bearing(X(0), L(0), scene.rig.cameras[0], uv, 1.0, ReprojectionResidual::kBearing);
  const Eigen::VectorXd rp = test::evaluateFactor(pixel, scene.values);
  const Eigen::VectorXd rb = test::evaluateFactor(bearing, scene.values);
  EXPECT_LT((rp - rb).norm(), 0.02 * rp.norm());
}

TEST(ReprojectionFactor, PixelJacobiansMatchAutodiffReference) {
  Scene scene;
  const Eigen::Vector3d p = pointSeenBy(scene, 1, 1.0);
  scene.values.insertPose(X(0), scene.body);
  scene.values.insertPoint(L(0), p + Eigen::Vector3d(0.1, 0.0, -0.05));
  const Eigen::Vector2d uv = pixelOf(scene, 1, p);
  const ReprojectionFactor factor(X(0), L(0), scene.rig.cameras[1], uv, 1.0);
  const std::unique_ptr<ceres::CostFunction> analytic = factor.costFunction();
  const std::unique_ptr<ceres::CostFunction> autodiff(reference::ReprojectionAutodiff::Create(
      scene.rig.cameras[1].model->parameters(), scene.rig.cameras[1].T_imu_cam, uv, 1.0));
  const double* blocks[2] = {scene.values.data(X(0)), scene.values.data(L(0))};
  double ra[2], rb[2], Jpa[14], Jpb[14], Jla[6], Jlb[6];
  double* ja[2] = {Jpa, Jla};
  double* jb[2] = {Jpb, Jlb};
  ASSERT_TRUE(analytic->Evaluate(blocks, ra, ja));
  ASSERT_TRUE(autodiff->Evaluate(blocks, rb, jb));
  EXPECT_NEAR(ra[0], rb[0], 1e-9);
  EXPECT_NEAR(ra[1], rb[1], 1e-9);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(Jla[i], Jlb[i], 1e-7 * std::max(1.0, std::abs(Jlb[i])));
}

TEST(ReprojectionFactor, PointOutsideTheLensCannotBeEvaluatedInPixels) {
  Scene scene;
  scene.values.insertPose(X(0), scene.body);
  // Straight behind cam0 (200 degrees lens: 100 degrees each side of its axis).
  scene.values.insertPoint(L(0), scene.body * (scene.rig.cameras[0].T_imu_cam * Eigen::Vector3d(0, 0, -3)));
  const ReprojectionFactor factor(X(0), L(0), scene.rig.cameras[0], Eigen::Vector2d(360, 360), 1.0);
  EXPECT_THROW(test::evaluateFactor(factor, scene.values), Error);
}

TEST(ReprojectionFactor, CreatedByNameFromYamlWithTheRig) {
  const Rig rig = test::backToBackRig();
  const Config config = Config::fromString(
      "type: reprojection\nkeys: [X3, L7]\nparams: {camera: 1, uv: [300, 410], sigma_px: 0.5, residual: bearing}\n"
      "loss: {type: huber, scale: 1.345}\n",
      "graph.yaml");
  const std::unique_ptr<Factor> factor = createFactor(config.root(), FactorContext{&rig});
  EXPECT_EQ(factor->type(), "reprojection");
  EXPECT_EQ(factor->keys(), (std::vector<Key>{X(3), L(7)}));
  EXPECT_EQ(factor->robustLoss().kind, RobustLoss::Kind::kHuber);
  EXPECT_NE(factor->loss(), nullptr);
}

TEST(ReprojectionFactor, BadMeasurementsAreErrors) {
  const Rig rig = test::backToBackRig();
  EXPECT_THROW(ReprojectionFactor(X(0), L(0), rig.cameras[0], Eigen::Vector2d(NAN, 3.0), 1.0), Error);
  EXPECT_THROW(ReprojectionFactor(X(0), L(0), rig.cameras[0], Eigen::Vector2d(3.0, 3.0), 0.0), Error);
  const Config no_rig = Config::fromString("type: reprojection\nkeys: [X0, L0]\nparams: {camera: 0, uv: [1, 2]}\n", "g.yaml");
  EXPECT_THROW(createFactor(no_rig.root()), Error);
  const Config bad_camera =
      Config::fromString("type: reprojection\nkeys: [X0, L0]\nparams: {camera: 5, uv: [1, 2]}\n", "g.yaml");
  EXPECT_THROW(createFactor(bad_camera.root(), FactorContext{&rig}), Error);
}

}  // namespace
}  // namespace mvp
