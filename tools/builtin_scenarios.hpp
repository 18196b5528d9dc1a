#pragma once
// Where `simulate` and `ablate` look up built-in scenario names (configs/scenarios/NAME.yaml).
#include <string>

namespace mvp::tools {

// ./configs/scenarios when it exists, else the one beside the program's source tree
// (build/bin/mvp_slam -> configs/scenarios).
std::string builtinScenarioDir();

}  // namespace mvp::tools
