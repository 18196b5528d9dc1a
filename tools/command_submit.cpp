// `mvp_slam submit`: a Hilti challenge submission zip from run folders.
#include <spdlog/spdlog.h>

#include "tools/commands.hpp"
#include "core/io/hilti_submission.hpp"

namespace mvp::tools {

Command addSubmitCommand(CLI::App& app) {
  auto* command = app.add_subcommand("submit", "package runs as a Hilti challenge submission zip");
  auto runs = std::make_shared<std::vector<std::string>>();
  auto names = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  command->add_option("--runs", *runs, "run folders (trajectory.tum + run.json)")->required();
  command->add_option("--names", *names, "sequence names, one per run (default: each run's dataset folder name)");
  command->add_option("--out", *out, "zip to write")->required();
  return {command, [runs, names, out] {
            const auto entries = collectSubmission(*runs, *names);
            writeSubmission(entries, *out);
            spdlog::info("wrote {} with {} trajectories", *out, entries.size());
            return 0;
          }};
}

}  // namespace mvp::tools
