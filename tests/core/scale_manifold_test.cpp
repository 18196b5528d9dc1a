#include "core/variables/scale_manifold.hpp"

#include <gtest/gtest.h>

#include "tests/support/factor_check.hpp"

namespace mvp {
namespace {

TEST(ScaleManifold, KeepsTheInvariantsAndStaysPositive) {
  const ScaleManifold manifold;
  EXPECT_EQ(test::manifoldInvariantFailures(manifold, Eigen::VectorXd::Constant(1, 2.0),
                                            Eigen::VectorXd::Constant(1, -0.7), Eigen::VectorXd::Constant(1, 0.3)),
            "");
  double x = 1.5, delta = -50.0, moved = 0.0;
  manifold.Plus(&x, &delta, &moved);
  EXPECT_GT(moved, 0.0);
}

}  // namespace
}  // namespace mvp
