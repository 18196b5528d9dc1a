#pragma once
// Each subcommand of `mvp_slam` adds itself to the app and returns the action to run when it is chosen.
#include <CLI/CLI.hpp>
#include <functional>

namespace mvp::tools {

struct Command {
  CLI::App* app;
  std::function<int()> action;
};

Command addRunCommand(CLI::App& app);
Command addListCommand(CLI::App& app);
Command addFloorplanCommand(CLI::App& app);
Command addEvalCommand(CLI::App& app);
Command addPlotCommand(CLI::App& app);
Command addSimulateCommand(CLI::App& app);
Command addConvertCommand(CLI::App& app);
Command addSubmitCommand(CLI::App& app);
Command addAblateCommand(CLI::App& app);
Command addVocabularyCommand(CLI::App& app);

}  // namespace mvp::tools
