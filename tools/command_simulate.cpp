// `mvp_slam simulate`: renders a synthetic sequence of a scenario into a dataset folder.
#include <iostream>
#include <optional>

#include "core/error.hpp"
#include "sim/contact_sheet.hpp"
#include "sim/simulation.hpp"
#include "tools/builtin_scenarios.hpp"
#include "tools/commands.hpp"

namespace mvp::tools {

Command addSimulateCommand(CLI::App& app) {
  auto* command = app.add_subcommand("simulate", "render a synthetic sequence to a dataset folder");
  auto options = std::make_shared<sim::SimulateOptions>();
  auto seed = std::make_shared<std::optional<std::uint64_t>>();
  auto duration = std::make_shared<std::optional<double>>();
  auto no_images = std::make_shared<bool>(false);
  auto sheet = std::make_shared<std::string>();
  auto digest = std::make_shared<bool>(false);
  command->add_option("--scenario", options->scenario, "scenario name (configs/scenarios) or YAML file")->required();
  auto* out = command->add_option("--out", options->out_dir, "dataset folder to write");
  command->add_option("--seed", *seed, "override the scenario's seed");
  command->add_option("--duration", *duration, "override the scenario's duration (s)")->check(CLI::PositiveNumber);
  command->add_option("--threads", options->threads, "rendering threads (0 = all cores)")->check(CLI::NonNegativeNumber);
  command->add_flag("--no-images", *no_images, "write IMU, ground truth and plan files only");
  command->add_flag("--measurements", options->measurements,
                    "also write landmarks.csv and observations.csv (landmarks and their noisy projections)");
  command->add_option("--contact-sheet", *sheet, "also write a PNG of a few frames of both cameras with labels");
  command
      ->add_flag("--digest", *digest,
                 "print the digest a render would carry in its scenario.json and write nothing "
                 "(a cached render whose digest differs is stale)")
      ->excludes(out);
  return {command, [options, seed, duration, no_images, sheet, digest] {
            options->seed = *seed;
            options->duration_s = *duration;
            options->render = !*no_images;
            options->scenario_dir = builtinScenarioDir();
            if (*digest) {
              std::cout << sim::simulatedSiteDigest(*options) << '\n';
              return 0;
            }
            if (options->out_dir.empty()) throw Error("simulate", "", "needs --out (the dataset folder to write) or --digest");
            sim::simulateToDataset(*options);
            if (!sheet->empty() && options->render) sim::writeContactSheet(options->out_dir, *sheet);
            return 0;
          }};
}

}  // namespace mvp::tools
