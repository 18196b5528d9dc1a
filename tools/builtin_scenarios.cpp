#include "tools/builtin_scenarios.hpp"

#include "core/io/project_file.hpp"

namespace mvp::tools {

std::string builtinScenarioDir() { return findProjectFile("configs/scenarios"); }

}  // namespace mvp::tools
