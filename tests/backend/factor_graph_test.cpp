#include "backend/factor_graph.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include "factors/plane_alignment_factor.hpp"
#include "factors/relative_4dof_factor.hpp"

namespace mvp {
namespace {

TEST(FactorGraph, AddRemoveQueryFixFree) {
  FactorGraph graph;
  const FactorId a = graph.emplace<Relative4DofFactor>(X(0), X(1), Pose4Dof{}, 0.1, 0.1);
  const FactorId b = graph.emplace<Relative4DofFactor>(X(1), X(2), Pose4Dof{}, 0.1, 0.1);
  const FactorId c = graph.emplace<PlaneAlignmentFactor>(W(0), F(0), 0.01, 0.01);
  EXPECT_EQ(graph.size(), 3u);
  EXPECT_EQ(graph.factorsOn(X(1)), (std::vector<FactorId>{a, b}));
  EXPECT_EQ(graph.keys(), (std::vector<Key>{F(0), W(0), X(0), X(1), X(2)}));
  EXPECT_EQ(graph.factor(c).type(), "plane_alignment");
  graph.remove(a);
  EXPECT_FALSE(graph.contains(a));
  EXPECT_EQ(graph.factorsOn(X(0)), std::vector<FactorId>{});
  EXPECT_THROW(graph.remove(a), Error);
  EXPECT_THROW(graph.factor(a), Error);
  graph.fix(F(0));
  EXPECT_TRUE(graph.isFixed(F(0)));
  graph.free(F(0));
  EXPECT_FALSE(graph.isFixed(F(0)));
  EXPECT_THROW(graph.add(nullptr), Error);
}

}  // namespace
}  // namespace mvp
