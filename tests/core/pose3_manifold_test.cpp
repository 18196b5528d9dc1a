#include "core/variables/pose3_manifold.hpp"

#include <gtest/gtest.h>

#include "core/geometry/so3.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

Eigen::VectorXd storage(const SE3& pose) {
  Eigen::VectorXd x(7);
  poseToStorage(pose, x.data());
  return x;
}

TEST(Pose3Manifold, KeepsTheManifoldInvariants) {
  const Pose3Manifold manifold;
  const SE3 a(so3::exp(Eigen::Vector3d(0.3, -1.2, 2.0)), Eigen::Vector3d(1, -2, 3));
  const SE3 b(so3::exp(Eigen::Vector3d(-2.5, 0.4, 0.1)), Eigen::Vector3d(-4, 0.5, 2));
  Eigen::VectorXd delta(6);
  delta << 0.2, -0.1, 0.4, 1.0, -0.5, 0.3;
  EXPECT_EQ(test::manifoldInvariantFailures(manifold, storage(a), delta, storage(b)), "");
  EXPECT_EQ(test::manifoldInvariantFailures(manifold, storage(SE3()), 1e-9 * delta, storage(a)), "");
}

TEST(Pose3Manifold, PlusIsTheRightPerturbationToFirstOrder) {
  const Pose3Manifold manifold;
  const SE3 a(so3::exp(Eigen::Vector3d(0.3, -1.2, 2.0)), Eigen::Vector3d(1, -2, 3));
  Vector6d xi;
  xi << 1e-5, -2e-5, 3e-5, 4e-5, 1e-5, -1e-5;
  Eigen::VectorXd moved(7);
  manifold.Plus(storage(a).data(), xi.data(), moved.data());
  const SE3 expected = a * SE3::exp(xi);
  EXPECT_LT((poseFromStorage(moved.data()).matrix() - expected.matrix()).norm(), 1e-9);
}

TEST(Pose3Manifold, LiftedJacobianTimesPlusJacobianIsTheTangentJacobian) {
  const SE3 a(so3::exp(Eigen::Vector3d(0.3, -1.2, 2.0)), Eigen::Vector3d(1, -2, 3));
  const Eigen::VectorXd x = storage(a);
  Eigen::Matrix<double, 2, 6, Eigen::RowMajor> tangent;
  tangent << 1, 2, 3, 4, 5, 6, -1, 0.5, 2, -3, 1, 0;
  Eigen::Matrix<double, 2, 7, Eigen::RowMajor> ambient;
  liftPoseJacobian<2>(x.data(), tangent, ambient.data());
  Eigen::Matrix<double, 7, 6, Eigen::RowMajor> plus;
  Pose3Manifold().PlusJacobian(x.data(), plus.data());
  EXPECT_LT((ambient * plus - tangent).norm(), 1e-12);
}

}  // namespace
}  // namespace mvp
