#include "core/variables/variable_type.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(VariableTypes, SizesAndManifoldsAgree) {
  for (const std::string& name : variable_types::names()) {
    const VariableType& type = variable_types::byName(name);
    EXPECT_EQ(type.name, name);
    if (type.make_manifold) {
      const auto manifold = type.make_manifold();
      EXPECT_EQ(manifold->AmbientSize(), type.ambient_size) << name;
      EXPECT_EQ(manifold->TangentSize(), type.tangent_size) << name;
    } else {
      EXPECT_TRUE(type.isEuclidean()) << name;
    }
  }
  EXPECT_THROW(variable_types::byName("quaternion"), Error);
}

TEST(VariableTypes, SphereBasedManifoldsKeepTheInvariants) {
  // Gravity direction (unit vector) and infinite plane (unit normal + distance) use Ceres' sphere.
  const auto gravity = variable_types::gravityDirection().make_manifold();
  EXPECT_EQ(test::manifoldInvariantFailures(*gravity, Eigen::Vector3d(0.1, -0.2, -1.0).normalized(),
                                            Eigen::Vector2d(0.2, -0.1), Eigen::Vector3d(0.5, 0.3, -0.8).normalized(), 1e-7),
            "");
  const auto plane = variable_types::infinitePlane().make_manifold();
  Eigen::VectorXd x(4), y(4);
  x << Eigen::Vector3d(1, 2, 0.5).normalized(), 3.0;
  y << Eigen::Vector3d(-0.5, 2, 1).normalized(), -1.0;
  EXPECT_EQ(test::manifoldInvariantFailures(*plane, x, Eigen::Vector3d(0.1, 0.2, -0.5), y, 1e-7), "");
}

}  // namespace
}  // namespace mvp
