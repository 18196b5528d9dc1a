// `mvp_slam run`: runs a pipeline configuration on a dataset folder.
#include <unistd.h>

#include "core/pipeline/run_pipeline.hpp"
#include "tools/commands.hpp"

namespace mvp::tools {

Command addRunCommand(CLI::App& app) {
  auto* command = app.add_subcommand("run", "run a pipeline on a dataset: writes trajectory.tum, run.json, ...");
  auto options = std::make_shared<RunOptions>();
  auto no_progress = std::make_shared<bool>(false);
  command->add_option("--config", options->config_path, "pipeline YAML (configs/*.yaml)")->required();
  command->add_option("--dataset", options->dataset_dir,
                      "dataset folder (ASL layout); none with a source that generates its data (simulator)");
  command->add_option("--out", options->output_dir, "run folder to write")->required();
  command->add_option("--set", options->overrides, "override a config key: a.b.c=value (repeatable)");
  command->add_flag("--no-progress", *no_progress, "no progress bar");
  return {command, [options, no_progress] {
            options->show_progress = !*no_progress;
            runPipeline(*options);
            return 0;
          }};
}

}  // namespace mvp::tools
