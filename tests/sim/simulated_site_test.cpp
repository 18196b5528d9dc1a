#include "sim/simulated_site.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/pose4dof.hpp"
#include "sim/scenario.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::sim {
namespace {

// demo_init_error moves init_pose.tum exactly 0.5 m and turns it exactly 5 deg, in a direction and a
// sense that change with the seed; the Gaussian keys of other scenarios draw nothing extra.
TEST(SimulatedSite, AFixedSizeErrorIsExactlyThatLargeInASeededDirection) {
  Scenario scenario = loadScenario(std::string(MVP_SOURCE_DIR) + "/configs/scenarios/demo_init_error.yaml");
  std::vector<double> directions;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    scenario.seed = seed;
    const SimulatedSite site = buildSimulatedSite(scenario, test::scratchDir());
    const SE3 truth = site.cameraPose(0, site.init_pose.t);
    const Eigen::Vector3d offset = site.init_pose.pose.translation() - truth.translation();
    EXPECT_NEAR(offset.head<2>().norm(), 0.5, 1e-9) << "seed " << seed;
    EXPECT_NEAR(offset.z(), 0.0, 1e-12);
    const double turn = std::remainder(yawOf(site.init_pose.pose.rotation()) - yawOf(truth.rotation()), 2 * M_PI);
    EXPECT_NEAR(std::abs(turn), 5.0 * M_PI / 180.0, 1e-6) << "seed " << seed;
    directions.push_back(std::atan2(offset.y(), offset.x()));
  }
  EXPECT_NE(directions[0], directions[1]);
  EXPECT_NE(directions[1], directions[2]);
}

}  // namespace
}  // namespace mvp::sim
