#include "sim/site_frames.hpp"

namespace mvp::sim {

RenderedView renderSiteFrame(const SimulatedSite& site, const SiteRenderer& renderer, std::size_t camera,
                             std::size_t frame) {
  const double t = site.frame_times.at(frame);
  const double blur = site.scenario.appearance.motion_blur_exposure_s;
  const SE3 pose = site.cameraPose(camera, t);
  if (blur <= 0) return renderer.render(camera, pose, frame);
  const SE3 pose_end = site.cameraPose(camera, t + blur);
  return renderer.render(camera, pose, frame, &pose_end);
}

}  // namespace mvp::sim
