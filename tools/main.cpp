// mvp_slam: the command line of MVP-SLAM. Every failure ends in one line on stderr and a non-zero exit.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/cfg/env.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <vector>

#include "core/error.hpp"
#include "tools/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"MVP-SLAM: visual-inertial SLAM localized in the as-planned floor plan"};
  app.require_subcommand(1);
  bool verbose = false;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "debug logging");
  app.add_flag("-q,--quiet", quiet, "warnings and errors only");

  std::vector<mvp::tools::Command> commands{mvp::tools::addRunCommand(app), mvp::tools::addListCommand(app),
                                            mvp::tools::addSimulateCommand(app),
                                            mvp::tools::addEvalCommand(app), mvp::tools::addPlotCommand(app),
                                            mvp::tools::addFloorplanCommand(app),
                                            mvp::tools::addConvertCommand(app), mvp::tools::addSubmitCommand(app),
                                            mvp::tools::addAblateCommand(app), mvp::tools::addVocabularyCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  spdlog::set_default_logger(spdlog::stderr_color_mt("mvp_slam"));
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_level(verbose ? spdlog::level::debug : quiet ? spdlog::level::warn : spdlog::level::info);
  // SPDLOG_LEVEL=trace (spdlog's own variable) overrides, for the per-frame tracking log.
  spdlog::cfg::load_env_levels();

  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.action();
    }
  } catch (const mvp::Error& e) {
    std::fprintf(stderr, "mvp_slam: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mvp_slam: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}
