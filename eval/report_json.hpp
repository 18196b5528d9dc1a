#pragma once
// The report.json fields of a trajectory and of a wall evaluation (docs/evaluation.md lists them all).
#include <nlohmann/json.hpp>

#include "eval/trajectory_evaluation.hpp"
#include "eval/wall_evaluation.hpp"

namespace mvp::eval {

// coverage, ape_2d_rmse_m, ape_3d_rmse_m, score_localization, score_slam, rpe_10m_*, and the details.
nlohmann::json trajectoryReportJson(const TrajectoryEvaluation& evaluation);
// {"wall_detection": {...}, "wall_matching": {...}}
nlohmann::json wallReportJson(const WallEvaluation& evaluation);

}  // namespace mvp::eval
