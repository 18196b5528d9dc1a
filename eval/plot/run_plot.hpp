#pragma once
// `mvp_slam plot`: one PNG that tells at a glance how a run went. The map panel shows the plan raster in
// metres (axes, grid, scale bar), the ground truth, the estimate, the initial pose and the detected walls
// coloured by match status; the panels below show the Localization and SLAM errors over time; a side
// column holds the legend and the report's numbers.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/io/tum.hpp"
#include "eval/plot/plan_raster.hpp"
#include "eval/trajectory_evaluation.hpp"
#include "eval/wall_evaluation.hpp"
#include "eval/wall_file.hpp"

namespace mvp::eval {

struct PlotScene {
  std::string title;
  std::optional<PlanRaster> plan;
  std::vector<StampedPose> reference;  // empty without ground truth
  std::vector<StampedPose> estimate;   // cam0, as it is to be drawn
  bool estimate_aligned = false;       // drawn after the SLAM alignment
  std::optional<StampedPose> initial_pose;
  std::vector<Wall> detected_walls;
  std::vector<Wall> ground_truth_walls;
  std::optional<WallEvaluation> walls;  // statuses of detected_walls
  std::optional<TrajectoryEvaluation> trajectory;
};

cv::Mat renderRunPlot(const PlotScene& scene);

struct PlotRequest {
  std::string dataset_dir;
  std::string run_dir;
  std::string out_path;  // .png
  bool aligned = false;  // draw the estimate after the SLAM alignment (for runs not in the plan frame)
};

// Loads the dataset's plan, ground truth (evaluated as `mvp_slam eval` does when present) and initial
// pose, and the run's trajectory and walls; writes the PNG atomically. Throws mvp::Error naming the file.
PlotScene loadPlotScene(const PlotRequest& request);
void plotRun(const PlotRequest& request);

}  // namespace mvp::eval
