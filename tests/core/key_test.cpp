#include "core/variables/key.hpp"

#include <gtest/gtest.h>

#include <unordered_set>

#include "core/error.hpp"

namespace mvp {
namespace {

TEST(Key, SymbolsKeepIdSpacesApart) {
  EXPECT_NE(X(3), V(3));
  EXPECT_NE(L(3), W(3));
  EXPECT_EQ(X(3), Key('X', 3));
  EXPECT_EQ(X(3).symbol(), 'X');
  EXPECT_EQ(X(3).index(), 3u);
  const std::unordered_set<Key> keys = {X(1), V(1), B(1), L(1), W(1), F(1), G(0), S(0)};
  EXPECT_EQ(keys.size(), 8u);
}

TEST(Key, OrdersBySymbolThenIndex) {
  EXPECT_LT(L(100), X(0));
  EXPECT_LT(X(2), X(10));
}

TEST(Key, PrintsAndParses) {
  EXPECT_EQ(X(12).str(), "X12");
  EXPECT_EQ(Key::parse("L4000000000"), L(4000000000ull));
  EXPECT_THROW(Key::parse("12"), Error);
  EXPECT_THROW(Key::parse("X"), Error);
  EXPECT_THROW(Key::parse("X1a"), Error);
  EXPECT_THROW(Key::parse("X-1"), Error);
}

}  // namespace
}  // namespace mvp
