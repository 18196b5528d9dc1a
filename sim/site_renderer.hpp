#pragma once
// Ray-cast rendering of the site through the rig's Kannala-Brandt cameras with Embree: 8-bit grayscale
// with vignetting and sensor noise, per-pixel COCO-panoptic labels with the label-noise model, and
// per-wall-run pixel counts (which walls a frame sees, for walls_gt.json visibility).
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "core/rig.hpp"
#include "sim/appearance.hpp"
#include "sim/scenario.hpp"
#include "sim/site_model.hpp"

namespace mvp::sim {

struct RenderedView {
  cv::Mat image;                      // CV_8UC1
  cv::Mat labels;                     // CV_8UC1 COCO ids; empty when labels are off
  std::vector<int> wall_run_pixels;   // per SiteModel wall run: pixels within the visibility depth band
};

struct RenderOptions {
  int threads = 0;                    // 0: hardware concurrency
  double visibility_max_depth_m = 8.0;
  double visibility_min_depth_m = 0.3;
};

class SiteRenderer {
 public:
  SiteRenderer(const SiteModel& model, const std::vector<RigCamera>& cameras, const AppearanceParams& appearance,
               std::uint64_t seed, const RenderOptions& options = {});
  ~SiteRenderer();
  SiteRenderer(const SiteRenderer&) = delete;
  SiteRenderer& operator=(const SiteRenderer&) = delete;

  // Renders camera `camera_index` at T_world_cam. `frame_seed` makes noise differ between frames.
  // With motion blur on, `T_world_cam_end` is the pose at the end of the exposure.
  RenderedView render(std::size_t camera_index, const SE3& T_world_cam, std::uint64_t frame_seed,
                      const SE3* T_world_cam_end = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvp::sim
