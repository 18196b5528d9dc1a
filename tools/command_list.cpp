// `mvp_slam list`: the registered plugin types.
#include <cstdio>

#include "core/pipeline/module.hpp"
#include "factors/factor.hpp"
#include "tools/commands.hpp"

namespace mvp::tools {

Command addListCommand(CLI::App& app) {
  auto* command = app.add_subcommand("list", "list the registered module and factor types");
  return {command, [] {
            std::printf("modules:\n");
            for (const auto& name : ModuleRegistry::instance().list()) std::printf("  %s\n", name.c_str());
            std::printf("factors:\n");
            for (const auto& name : FactorRegistry::instance().list()) std::printf("  %s\n", name.c_str());
            return 0;
          }};
}

}  // namespace mvp::tools
