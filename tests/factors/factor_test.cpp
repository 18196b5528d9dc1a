#include "factors/factor.hpp"

#include <gtest/gtest.h>

#include "core/config/config.hpp"

namespace mvp {
namespace {

TEST(FactorRegistry, HoldsEveryBuiltInPlugin) {
  for (const char* name : {"reprojection", "imu_preintegration", "bias_random_walk", "plane_projection",
                           "plane_alignment", "relative_4dof", "plan_prior", "pose_prior", "pose_prior_4dof",
                           "imu_gravity_scale", "bias_prior"}) {
    EXPECT_TRUE(FactorRegistry::instance().contains(name)) << name;
  }
}

TEST(FactorRegistry, UnknownTypeListsTheKnownOnes) {
  const Config config = Config::fromString("type: reprojektion\nkeys: [X0, L0]\n", "graph.yaml");
  try {
    createFactor(config.root());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown factor type 'reprojektion'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("relative_4dof"), std::string::npos) << e.what();
  }
}

TEST(CreateFactor, BadKeysAndParamsNameTheEntry) {
  const Config bad_key = Config::fromString("type: plane_alignment\nkeys: [W0, 12]\n", "graph.yaml");
  try {
    createFactor(bad_key.root());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.source(), "graph.yaml");
    EXPECT_NE(e.location().find("keys"), std::string::npos);
  }
  const Config missing = Config::fromString("type: relative_4dof\nkeys: [X0, X1]\nparams: {yaw: 0.1}\n", "graph.yaml");
  try {
    createFactor(missing.root());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.source(), "graph.yaml");
    EXPECT_NE(e.location().find("params.t"), std::string::npos) << e.what();
  }
}

TEST(CreateFactor, NanMeasurementIsAnErrorNamingTheFactor) {
  const Config nan = Config::fromString(
      "type: relative_4dof\nkeys: [X0, X1]\nparams: {yaw: .nan, t: [1, 0, 0], sigma_yaw: 0.1, sigma_translation: 0.1}\n",
      "graph.yaml");
  try {
    createFactor(nan.root());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("relative_4dof"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvp
