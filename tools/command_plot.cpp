// `mvp_slam plot`: the plan, ground truth, estimate, initial pose and detected walls of a run, with its
// errors over time, in one PNG.
#include <memory>

#include "eval/plot/run_plot.hpp"
#include "tools/commands.hpp"

namespace mvp::tools {

Command addPlotCommand(CLI::App& app) {
  auto* command = app.add_subcommand("plot", "plot plan, ground truth, estimate and matched walls: writes a PNG");
  auto request = std::make_shared<eval::PlotRequest>();
  command->add_option("--dataset", request->dataset_dir, "dataset folder (floorplan.png, groundtruth.tum, ...)")
      ->required();
  command->add_option("--run", request->run_dir, "run folder (trajectory.tum, walls.json)")->required();
  command->add_option("--out", request->out_path, "PNG to write")->required();
  command->add_flag("--aligned", request->aligned,
                    "draw the estimate after the SLAM alignment to the ground truth (for runs not in the plan frame)");
  return {command, [request] {
            eval::plotRun(*request);
            return 0;
          }};
}

}  // namespace mvp::tools
