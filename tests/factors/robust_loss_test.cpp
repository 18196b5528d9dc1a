#include "factors/robust_loss.hpp"

#include <gtest/gtest.h>

namespace mvp {
namespace {

TEST(RobustLoss, FromConfigMakesTheNamedLoss) {
  for (const char* name : {"huber", "cauchy", "tukey"}) {
    const Config config = Config::fromString(std::string("type: ") + name + "\nscale: 2.0\n", "loss.yaml");
    const RobustLoss loss = RobustLoss::fromConfig(config.root());
    EXPECT_EQ(loss.name(), name);
    EXPECT_EQ(loss.scale, 2.0);
    const std::unique_ptr<ceres::LossFunction> f = loss.make();
    ASSERT_NE(f, nullptr);
    double rho[3];
    f->Evaluate(100.0, rho);  // far outlier: down-weighted
    EXPECT_LT(rho[0], 100.0);
  }
  const Config none = Config::fromString("type: none\n", "loss.yaml");
  EXPECT_EQ(RobustLoss::fromConfig(none.root()).make(), nullptr);
}

TEST(RobustLoss, UnknownTypeOrBadScaleIsAnError) {
  EXPECT_THROW(RobustLoss::fromConfig(Config::fromString("type: welsch\nscale: 1\n", "l.yaml").root()), Error);
  EXPECT_THROW(RobustLoss::fromConfig(Config::fromString("type: huber\nscale: 0\n", "l.yaml").root()), Error);
  EXPECT_THROW(RobustLoss::fromConfig(Config::fromString("type: huber\n", "l.yaml").root()), Error);
}

}  // namespace
}  // namespace mvp
