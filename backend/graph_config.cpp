#include "backend/graph_config.hpp"

namespace mvp {

GraphProblem loadGraphProblem(const ConfigNode& root, const FactorContext& context) {
  GraphProblem problem;
  for (const ConfigNode& variable : root.list("variables")) {
    Key key;
    try {
      key = Key::parse(variable.get<std::string>("key"));
    } catch (const Error& e) {
      if (e.source() == variable.source()) throw;
      variable.fail("key", e.reason());
    }
    const std::string type_name = variable.get<std::string>("type");
    const VariableType* type = nullptr;
    try {
      type = &variable_types::byName(type_name);
    } catch (const Error& e) {
      variable.fail("type", e.reason());
    }
    const auto value = variable.get<std::vector<double>>("value");
    if (static_cast<int>(value.size()) != type->ambient_size) {
      variable.fail("value", "a '" + type_name + "' has " + std::to_string(type->ambient_size) + " numbers, got " +
                                 std::to_string(value.size()));
    }
    if (problem.values.contains(key)) variable.fail("key", "variable " + key.str() + " is defined twice");
    problem.values.insert(key, *type, value.data());
    if (variable.get<bool>("fixed", false)) problem.graph.fix(key);
  }
  for (const ConfigNode& entry : root.list("factors")) problem.graph.add(createFactor(entry, context));
  if (root.has("solver")) problem.solver = OptimizerOptions::fromConfig(root.child("solver"));
  return problem;
}

}  // namespace mvp
