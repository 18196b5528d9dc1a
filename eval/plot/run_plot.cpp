#include "eval/plot/run_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/io/asl_dataset.hpp"
#include "eval/plot/drawing.hpp"
#include "eval/plot/error_panel.hpp"
#include "eval/plot/legend.hpp"
#include "eval/plot/map_panel.hpp"
#include "eval/plot/map_view.hpp"
#include "eval/run_evaluation.hpp"

namespace fs = std::filesystem;

namespace mvp::eval {
namespace {

constexpr int kCanvasWidth = 1760;
constexpr int kMapLeft = 90;
constexpr int kMapTop = 100;
constexpr int kMapWidth = 1260;
constexpr int kSidebarLeft = kMapLeft + kMapWidth + 40;
constexpr int kErrorPanelHeight = 170;
constexpr int kErrorPanelGap = 75;

struct WallStyle {
  std::string label;
  cv::Scalar colour;
  LegendEntry::Style style;
};

// How a detected wall is drawn: by its evaluation when there is ground truth, else by its own state.
WallStyle styleOf(const Wall& wall, const DetectionOutcome* outcome) {
  if (wall.state != "confirmed") return {"tentative / rejected wall", draw::colour::kWallTentative, LegendEntry::Style::kDashed};
  if (!outcome) {
    return wall.plan_face ? WallStyle{"wall matched to plan", draw::colour::kWallCorrect, LegendEntry::Style::kThickLine}
                          : WallStyle{"wall, no plan match", draw::colour::kWallUnmatched, LegendEntry::Style::kThickLine};
  }
  switch (outcome->detection) {
    case DetectionStatus::kFalsePositive:  // whether matched or not: being there at all is the fault
      return {"false wall (no as-built wall)", draw::colour::kWallFalse, LegendEntry::Style::kThickLine};
    case DetectionStatus::kDuplicate:
    case DetectionStatus::kIgnored:
      return {"duplicate / outside reference", draw::colour::kWallOther, LegendEntry::Style::kThickLine};
    case DetectionStatus::kTentative:
      return {"tentative / rejected wall", draw::colour::kWallTentative, LegendEntry::Style::kDashed};
    case DetectionStatus::kTruePositive:
      break;
  }
  switch (outcome->match) {
    case MatchStatus::kCorrect:
      return {"wall, correct plan match", draw::colour::kWallCorrect, LegendEntry::Style::kThickLine};
    case MatchStatus::kWrong:
      return {"wall, wrong plan match", draw::colour::kWallWrong, LegendEntry::Style::kThickLine};
    case MatchStatus::kMissed:
      return {"wall, not matched to plan", draw::colour::kWallUnmatched, LegendEntry::Style::kThickLine};
    default:
      return {"wall, rightly unmatched", draw::colour::kWallCorrect, LegendEntry::Style::kThickLine};
  }
}

PlanBounds sceneBounds(const PlotScene& scene) {
  PlanBounds bounds;
  for (const StampedPose& p : scene.reference) bounds.add(p.pose.translation().head<2>());
  for (const StampedPose& p : scene.estimate) bounds.add(p.pose.translation().head<2>());
  if (scene.initial_pose) bounds.add(scene.initial_pose->pose.translation().head<2>());
  for (const Wall& wall : scene.detected_walls) {
    bounds.add(wall.face.p0);
    bounds.add(wall.face.p1);
  }
  if (!bounds.valid() && scene.plan) {
    bounds.add(scene.plan->origin);
    bounds.add(scene.plan->origin + Eigen::Vector2d(scene.plan->widthMetres(), scene.plan->heightMetres()));
  }
  if (!bounds.valid()) bounds.add(Eigen::Vector2d::Zero());
  const Eigen::Vector2d extent = bounds.max - bounds.min;
  const double margin = std::max(1.5, 0.06 * extent.maxCoeff());
  bounds.min -= Eigen::Vector2d::Constant(margin);
  bounds.max += Eigen::Vector2d::Constant(margin);
  return bounds;
}

std::vector<cv::Point> pixelPath(const MapView& view, const std::vector<StampedPose>& poses) {
  std::vector<cv::Point> points;
  points.reserve(poses.size());
  for (const StampedPose& p : poses) points.push_back(view.toPixel(p.pose.translation().head<2>()));
  return points;
}

// A wall segment in panel pixels, cut to the map panel (walls of the whole site reach past a zoomed
// view); false when none of it is inside.
bool wallInPanel(const MapView& view, const WallFace& face, cv::Point2d* a, cv::Point2d* b) {
  cv::Point pa = view.toPixel(face.p0), pb = view.toPixel(face.p1);
  if (!cv::clipLine(view.panel(), pa, pb)) return false;
  *a = pa;
  *b = pb;
  return true;
}

void drawInitialPose(cv::Mat& canvas, const MapView& view, const SE3& T_plan_cam0) {
  const cv::Point centre = view.toPixel(T_plan_cam0.translation().head<2>());
  // cam0 looks along its z axis; its direction in the plan shows where the run starts facing.
  const Eigen::Vector3d forward = T_plan_cam0.rotation().col(2);
  if (forward.head<2>().norm() > 0.2) {
    const Eigen::Vector2d d = forward.head<2>().normalized();
    const cv::Point tip(centre.x + static_cast<int>(std::lround(36 * d.x())),
                        centre.y - static_cast<int>(std::lround(36 * d.y())));
    cv::arrowedLine(canvas, centre, tip, draw::colour::kText, 2, cv::LINE_AA, 0, 0.3);
  }
  cv::circle(canvas, centre, 9, draw::colour::kInitialPose, cv::FILLED, cv::LINE_AA);
  cv::circle(canvas, centre, 9, draw::colour::kText, 2, cv::LINE_AA);
}

// "runs/a/" and "runs/a" both name "a".
std::string folderName(const std::string& dir) {
  const fs::path path = fs::path(dir).lexically_normal();
  return path.has_filename() ? path.filename().string() : path.parent_path().filename().string();
}

std::vector<std::string> numberLines(const PlotScene& scene) {
  std::vector<std::string> lines;
  char text[160];
  if (scene.trajectory) {
    const TrajectoryEvaluation& t = *scene.trajectory;
    std::snprintf(text, sizeof(text), "coverage      %.2f %%", 100.0 * t.coverage);
    lines.push_back(text);
    std::snprintf(text, sizeof(text), "Localization  %.3f m  score %.1f", t.ape_2d.rmse, t.score_localization);
    lines.push_back(text);
    std::snprintf(text, sizeof(text), "SLAM          %.3f m  score %.1f", t.ape_3d.rmse, t.score_slam);
    lines.push_back(text);
    if (t.rpe.translation_m.count > 0) {
      std::snprintf(text, sizeof(text), "RPE/%.0f m     %.3f m  %.2f deg", t.rpe.delta_m, t.rpe.translation_m.rmse,
                    t.rpe.rotation_deg.rmse);
    } else {
      std::snprintf(text, sizeof(text), "RPE/%.0f m     n/a (shorter path)", t.rpe.delta_m);
    }
    lines.push_back(text);
  } else {
    lines.push_back("no ground truth: not scored");
  }
  if (scene.walls) {
    const WallEvaluation& w = *scene.walls;
    std::snprintf(text, sizeof(text), "walls detect  P %.2f R %.2f F1 %.2f", w.detection.precision(),
                  w.detection.recall(), w.detection.f1());
    lines.push_back(text);
    std::snprintf(text, sizeof(text), "walls match   P %.2f R %.2f F1 %.2f", w.matching.precision(),
                  w.matching.recall(), w.matching.f1());
    lines.push_back(text);
  } else {
    std::snprintf(text, sizeof(text), "walls: %zu detected (no walls_gt.json)", scene.detected_walls.size());
    lines.push_back(text);
  }
  return lines;
}

}  // namespace

cv::Mat renderRunPlot(const PlotScene& scene) {
  const PlanBounds bounds = sceneBounds(scene);
  const Eigen::Vector2d extent = bounds.max - bounds.min;
  const int map_height = std::clamp(static_cast<int>(std::lround(kMapWidth * extent.y() / extent.x())), 480, 1000);
  const bool has_errors = scene.trajectory && !scene.trajectory->per_pose.empty();
  const int errors_top = kMapTop + map_height + 90;
  const int height = has_errors ? errors_top + 2 * (kErrorPanelHeight + kErrorPanelGap) : kMapTop + map_height + 70;
  cv::Mat canvas(height, kCanvasWidth, CV_8UC3, cv::Scalar(255, 255, 255));

  // Title and the one-line verdict.
  draw::text(canvas, scene.title, {kMapLeft - 60, 38}, 0.8, draw::colour::kText, draw::Align::kLeft, 2);

  // Map panel.
  const MapView view(bounds, cv::Rect(kMapLeft, kMapTop, kMapWidth, map_height));
  if (scene.plan) drawPlanBackground(canvas, view, *scene.plan);
  drawMapAxes(canvas, view);
  std::vector<LegendEntry> legend;
  if (scene.plan) legend.push_back({"floor plan (as planned)", cv::Scalar(110, 110, 110), LegendEntry::Style::kThickLine});

  // Reference walls no detection found, thin, under everything else.
  bool any_missed = false;
  if (scene.walls) {
    std::vector<bool> detected(scene.ground_truth_walls.size(), false);
    for (const DetectionOutcome& outcome : scene.walls->detections) {
      if (outcome.detection == DetectionStatus::kTruePositive) detected[*outcome.ground_truth] = true;
    }
    for (std::size_t g = 0; g < scene.ground_truth_walls.size(); ++g) {
      if (!scene.walls->in_reference[g] || detected[g]) continue;
      cv::Point2d a, b;
      if (!wallInPanel(view, scene.ground_truth_walls[g].face, &a, &b)) continue;
      draw::dashedLine(canvas, a, b, draw::colour::kWallMissed, 3);
      any_missed = true;
    }
  }
  if (any_missed) legend.push_back({"as-built wall not detected", draw::colour::kWallMissed, LegendEntry::Style::kDashed});

  draw::polyline(canvas, pixelPath(view, scene.reference), draw::colour::kGroundTruth, 2);
  if (!scene.reference.empty()) legend.push_back({"ground truth (cam0)", draw::colour::kGroundTruth, LegendEntry::Style::kLine});
  draw::polyline(canvas, pixelPath(view, scene.estimate), draw::colour::kEstimate, 2);
  legend.push_back({scene.estimate_aligned ? "estimate, SE3-aligned to GT" : "estimate (plan frame)",
                    draw::colour::kEstimate, LegendEntry::Style::kLine});

  // Detected walls by status; the legend lists the statuses that occur, in drawing order.
  std::vector<std::string> wall_labels;
  for (std::size_t k = 0; k < scene.detected_walls.size(); ++k) {
    const Wall& wall = scene.detected_walls[k];
    const DetectionOutcome* outcome = scene.walls ? &scene.walls->detections[k] : nullptr;
    const WallStyle style = styleOf(wall, outcome);
    cv::Point2d a, b;
    if (!wallInPanel(view, wall.face, &a, &b)) continue;
    if (style.style == LegendEntry::Style::kDashed) {
      draw::dashedLine(canvas, a, b, style.colour, 2);
    } else {
      cv::line(canvas, cv::Point(a), cv::Point(b), style.colour, 5, cv::LINE_AA);
    }
    if (std::find(wall_labels.begin(), wall_labels.end(), style.label) == wall_labels.end()) {
      wall_labels.push_back(style.label);
      legend.push_back({style.label, style.colour, style.style});
    }
  }
  if (scene.initial_pose) {
    drawInitialPose(canvas, view, scene.initial_pose->pose);
    legend.push_back({"initial pose (init_pose.tum)", draw::colour::kInitialPose, LegendEntry::Style::kMarker});
  }
  drawScaleBar(canvas, view);

  // Side column: legend, then the numbers.
  draw::text(canvas, "Legend", {kSidebarLeft, kMapTop + 4}, 0.6, draw::colour::kText, draw::Align::kLeft, 2);
  int y = drawLegend(canvas, {kSidebarLeft, kMapTop + 14}, legend) + 30;
  draw::text(canvas, "Report", {kSidebarLeft, y}, 0.6, draw::colour::kText, draw::Align::kLeft, 2);
  y += 10;
  for (const std::string& line : numberLines(scene)) {
    y += 26;
    draw::text(canvas, line, {kSidebarLeft, y}, 0.48, draw::colour::kText);
  }

  // Error-over-time panels.
  if (has_errors) {
    const TrajectoryEvaluation& t = *scene.trajectory;
    ErrorSeries localization{"Localization error [m]: plan frame, 2D, no alignment", {}, {},
                             draw::colour::kWallUnmatched, t.t_first_evaluated - t.t_first_reference,
                             scene.reference.empty() ? 0.0 : scene.reference.back().t - t.t_first_reference};
    ErrorSeries slam = localization;
    slam.title = "SLAM error [m]: 3D, after SE3 alignment without scale";
    slam.colour = draw::colour::kWallCorrect;
    for (const PoseError& e : t.per_pose) {
      localization.t.push_back(e.t - t.t_first_reference);
      localization.value.push_back(e.error_2d);
      slam.t.push_back(e.t - t.t_first_reference);
      slam.value.push_back(e.error_3d);
    }
    const cv::Rect first(kMapLeft, errors_top, kMapWidth, kErrorPanelHeight);
    drawErrorPanel(canvas, first, localization);
    const cv::Rect second(kMapLeft, errors_top + kErrorPanelHeight + kErrorPanelGap, kMapWidth, kErrorPanelHeight);
    drawErrorPanel(canvas, second, slam);
    draw::text(canvas, "time since the first ground-truth pose [s]",
               {kMapLeft + kMapWidth / 2, second.y + second.height + 42}, 0.5, draw::colour::kText,
               draw::Align::kCentre);
  }
  return canvas;
}

PlotScene loadPlotScene(const PlotRequest& request) {
  if (!fs::is_directory(request.dataset_dir)) throw Error(request.dataset_dir, "", "dataset folder not found");
  if (!fs::is_directory(request.run_dir)) throw Error(request.run_dir, "", "run folder not found");
  const AslDataset dataset = AslDataset::open(request.dataset_dir);
  PlotScene scene;
  scene.title = "MVP-SLAM run '" + folderName(request.run_dir) + "' on dataset '" + folderName(request.dataset_dir) + "'";
  if (const std::string png = dataset.path("floorplan.png"); !png.empty()) {
    scene.plan = loadPlanRaster(png, dataset.path("floorplan.yaml"));
  }
  if (const std::string init = dataset.path("init_pose.tum"); !init.empty()) {
    const std::vector<StampedPose> poses = readTum(init);
    if (poses.empty()) throw Error(init, "", "holds no pose");
    scene.initial_pose = poses.front();
  }
  if (!dataset.path("groundtruth.tum").empty()) {
    EvaluationRequest evaluation_request;
    evaluation_request.dataset_dir = request.dataset_dir;
    evaluation_request.run_dir = request.run_dir;
    RunEvaluation evaluation = evaluateRun(evaluation_request);
    scene.reference = std::move(evaluation.reference);
    scene.estimate = std::move(evaluation.estimate);
    scene.detected_walls = std::move(evaluation.detected_walls);
    scene.ground_truth_walls = std::move(evaluation.ground_truth_walls);
    scene.walls = std::move(evaluation.walls);
    scene.trajectory = std::move(evaluation.trajectory);
  } else {
    if (request.aligned) throw Error(request.dataset_dir, "", "--aligned needs the dataset's groundtruth.tum");
    const std::string trajectory = (fs::path(request.run_dir) / "trajectory.tum").string();
    if (!fs::exists(trajectory)) throw Error(trajectory, "", "estimated trajectory not found");
    scene.estimate = readTum(trajectory);
    if (const fs::path walls = fs::path(request.run_dir) / "walls.json"; fs::exists(walls)) {
      scene.detected_walls = readWallFile(walls.string(), WallFileKind::kDetected);
    }
  }
  if (request.aligned) {
    for (StampedPose& pose : scene.estimate) pose.pose = scene.trajectory->T_reference_estimate * pose.pose;
    scene.estimate_aligned = true;
  }
  return scene;
}

void plotRun(const PlotRequest& request) {
  const cv::Mat image = renderRunPlot(loadPlotScene(request));
  // imwrite picks the encoder from the extension, so the temporary keeps ".png".
  const fs::path out(request.out_path);
  const fs::path temporary = out.parent_path() / (out.stem().string() + ".tmp" + out.extension().string());
  std::error_code ec;
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path(), ec);
  bool written = false;
  try {
    written = cv::imwrite(temporary.string(), image);
  } catch (const cv::Exception& e) {
    throw Error(request.out_path, "", std::string("cannot write the image: ") + e.what());
  }
  if (!written) throw Error(request.out_path, "", "cannot write the image (is the extension .png?)");
  fs::rename(temporary, out, ec);
  if (ec) throw Error(request.out_path, "", "cannot replace the file: " + ec.message());
}

}  // namespace mvp::eval
