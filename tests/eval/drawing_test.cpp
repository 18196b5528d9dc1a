#include "eval/plot/drawing.hpp"

#include <gtest/gtest.h>

namespace mvp::eval {
namespace {

TEST(Drawing, NiceStepsAreOneTwoFiveTimesPowersOfTen) {
  EXPECT_DOUBLE_EQ(draw::niceStep(40.0, 8), 5.0);
  EXPECT_DOUBLE_EQ(draw::niceStep(13.0, 8), 2.0);
  EXPECT_DOUBLE_EQ(draw::niceStep(0.9, 8), 0.1);
  EXPECT_DOUBLE_EQ(draw::niceStep(130.0, 10), 10.0);
  EXPECT_DOUBLE_EQ(draw::niceStep(0.0, 8), 1.0);
}

TEST(Drawing, TickLabelsHaveTheDecimalsOfTheStep) {
  EXPECT_EQ(draw::tickLabel(10.0, 5.0), "10");
  EXPECT_EQ(draw::tickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(draw::tickLabel(-1e-17, 0.5), "0.0");
}

}  // namespace
}  // namespace mvp::eval
