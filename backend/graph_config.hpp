#pragma once
// A whole optimization problem written in YAML (tests, examples, debugging dumps):
//   variables: [{key: X0, type: pose3, value: [qx, qy, qz, qw, x, y, z], fixed: true}, ...]
//   factors:   [{type: relative_4dof, keys: [X0, X1], params: {...}, loss: {type: huber, scale: 1}}, ...]
//   solver:    {linear_solver: sparse_normal_cholesky, ...}   (optional, see optimizer_options.hpp)
// Variable types are the names of core/variables/variable_type.hpp; factors are created by name.
#include "backend/factor_graph.hpp"
#include "backend/optimizer_options.hpp"
#include "backend/values.hpp"

namespace mvp {

struct GraphProblem {
  Values values;
  FactorGraph graph;
  OptimizerOptions solver;
};

GraphProblem loadGraphProblem(const ConfigNode& root, const FactorContext& context = {});

}  // namespace mvp
