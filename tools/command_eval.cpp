// `mvp_slam eval`: scores a run (or any TUM trajectory) by the Hilti 2026 rules and the wall protocol.
// report.json goes to --out or, without it, to stdout; the one-line summary always goes to stderr.
#include <cstdio>
#include <iostream>
#include <memory>

#include "core/error.hpp"
#include "core/io/json_file.hpp"
#include "eval/run_evaluation.hpp"
#include "tools/commands.hpp"

namespace mvp::tools {
namespace {

struct EvalArguments {
  eval::EvaluationRequest request;
  std::string estimate_frame = "cam0";
  std::string out;
};

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto* command = app.add_subcommand("eval", "score a run against the reference trajectory and walls: writes report.json");
  auto arguments = std::make_shared<EvalArguments>();
  eval::EvaluationRequest& request = arguments->request;
  command->add_option("--dataset", request.dataset_dir, "dataset folder (groundtruth.tum, walls_gt.json, calib/)");
  command->add_option("--run", request.run_dir, "run folder (trajectory.tum, walls.json, map.ply)");
  command->add_option("--gt", request.reference_path, "reference TUM file (instead of the dataset's groundtruth.tum)");
  command->add_option("--est", request.estimate_path, "estimated TUM file (instead of the run's trajectory.tum)");
  command->add_option("--walls", request.walls_path, "detected walls JSON (instead of the run's walls.json)");
  command->add_option("--est-frame", arguments->estimate_frame, "body of the estimate: cam0 (default) or imu")
      ->check(CLI::IsMember({"cam0", "imu"}));
  command->add_option("--calib", request.calibration_path,
                      "Kalibr kalibr_imucam_chain.yaml for --est-frame imu (default: the dataset's calib/)");
  command->add_option("--out", arguments->out, "report.json to write (default: JSON on stdout)");
  return {command, [arguments] {
            arguments->request.estimate_frame = eval::parseEstimateFrame(arguments->estimate_frame);
            const eval::RunEvaluation evaluation = eval::evaluateRun(arguments->request);
            const nlohmann::json report = eval::reportJson(evaluation);
            if (arguments->out.empty()) {
              std::cout << report.dump(2) << std::endl;
            } else {
              writeJsonFile(arguments->out, report);
            }
            std::fprintf(stderr, "eval: %s\n", eval::summaryLine(evaluation).c_str());
            return 0;
          }};
}

}  // namespace mvp::tools
