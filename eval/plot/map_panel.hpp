#pragma once
// The map panel's furniture: the plan raster underneath, a metric grid with labelled ticks around the
// panel, and a scale bar.
#include <opencv2/core.hpp>

#include "eval/plot/map_view.hpp"
#include "eval/plot/plan_raster.hpp"

namespace mvp::eval {

// Walls of the plan drawn mid-grey so that trajectories and walls drawn over them stand out.
void drawPlanBackground(cv::Mat& canvas, const MapView& view, const PlanRaster& plan);
// Grid lines inside the panel, ticks and labels (metres) below and left of it, the frame around it.
void drawMapAxes(cv::Mat& canvas, const MapView& view);
// A bar of a round length (1/5 of the panel or so) below the panel's bottom-left corner.
void drawScaleBar(cv::Mat& canvas, const MapView& view);

}  // namespace mvp::eval
