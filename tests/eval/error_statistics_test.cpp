#include "eval/error_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mvp::eval {
namespace {

TEST(ErrorStatistics, KnownValues) {
  const ErrorStatistics s = summarizeErrors({3.0, 1.0, 4.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(summarizeErrors({5.0, 1.0, 2.0}).median, 2.0);
}

TEST(ErrorStatistics, EmptyIsAllZero) {
  const ErrorStatistics s = summarizeErrors({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.rmse, 0.0);
  EXPECT_EQ(s.max, 0.0);
}

}  // namespace
}  // namespace mvp::eval
