// Subcommands of the command-line contract whose capability has not landed yet. They accept the contract's
// arguments (so scripts can be written against them) and exit with a clear message.
#include <cstdio>
#include <memory>
#include <string>

#include "tools/commands.hpp"

namespace mvp::tools {
namespace {

Command pending(CLI::App& app, const std::string& name, const std::string& description, const std::string& issue) {
  auto* command = app.add_subcommand(name, description + " [not available yet]");
  command->allow_extras();
  return {command, [name, issue] {
            std::fprintf(stderr, "mvp_slam: error: '%s' is not available yet (it lands with the %s issue)\n",
                         name.c_str(), issue.c_str());
            return 2;
          }};
}

}  // namespace

std::vector<Command> addPendingCommands(CLI::App& app) {
  return {
      pending(app, "ablate", "run scenarios x configs x seeds and write the tables", "evaluation"),
  };
}

}  // namespace mvp::tools
