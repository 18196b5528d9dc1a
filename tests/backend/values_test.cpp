#include "backend/values.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/geometry/so3.hpp"

namespace mvp {
namespace {

TEST(Values, TypedRoundTrips) {
  Values values;
  const SE3 pose(so3::exp(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(1, 2, 3));
  values.insertPose(X(0), pose);
  values.insertPose(X(1), pose, true);
  values.insertVelocity(V(0), Eigen::Vector3d(1, 0, 0));
  ImuBias bias;
  bias.accel.z() = 0.1;
  values.insertBias(B(0), bias);
  values.insertPoint(L(0), Eigen::Vector3d(4, 5, 6));
  values.insertVerticalPlane(W(0), VerticalPlane{0.3, 2.0});
  values.insertGravityDirection(G(0), Eigen::Vector3d(0, 0, -2));
  values.insertScale(S(0), 2.5);
  EXPECT_EQ(values.size(), 8u);
  EXPECT_LT((values.pose(X(0)).matrix() - pose.matrix()).norm(), 1e-12);
  EXPECT_EQ(values.type(X(0)).name, "pose3");
  EXPECT_EQ(values.type(X(1)).name, "pose4dof");
  EXPECT_EQ(values.bias(B(0)).accel.z(), 0.1);
  EXPECT_EQ(values.point(L(0)), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(values.verticalPlane(W(0)).distance, 2.0);
  EXPECT_EQ(values.gravityDirection(G(0)), Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(values.scale(S(0)), 2.5);
  EXPECT_EQ(values.keys().front(), B(0));
}

TEST(Values, StorageStaysPutWhileVariablesAreAdded) {
  Values values;
  values.insertPoint(L(0), Eigen::Vector3d(1, 2, 3));
  const double* before = values.data(L(0));
  for (int j = 1; j < 5000; ++j) values.insertPoint(L(j), Eigen::Vector3d::Zero());
  EXPECT_EQ(values.data(L(0)), before);
  EXPECT_EQ(before[2], 3.0);
}

TEST(Values, CopiesAreDeep) {
  Values a;
  a.insertPoint(L(0), Eigen::Vector3d(1, 2, 3));
  Values b = a;
  b.setPoint(L(0), Eigen::Vector3d::Zero());
  EXPECT_EQ(a.point(L(0)), Eigen::Vector3d(1, 2, 3));
}

TEST(Values, MisuseIsAnError) {
  Values values;
  values.insertPoint(L(0), Eigen::Vector3d::Zero());
  EXPECT_THROW(values.insertPoint(L(0), Eigen::Vector3d::Zero()), Error);
  EXPECT_THROW(values.pose(L(0)), Error);
  EXPECT_THROW(values.point(L(1)), Error);
  EXPECT_THROW(values.erase(L(1)), Error);
  EXPECT_THROW(values.insert(X(0), variable_types::pose3(), Eigen::VectorXd::Zero(6)), Error);
  EXPECT_THROW(values.insertScale(S(0), -1.0), Error);
  values.erase(L(0));
  EXPECT_FALSE(values.contains(L(0)));
}

}  // namespace
}  // namespace mvp
