#include "sim/site_frames.hpp"

namespace mvp::sim {
namespace {

// The pose at the frame's stamp, blurred over the exposure when the scenario has one.
RenderedView renderSiteFrame(const SimulatedSite& site, const SiteRenderer& renderer, std::size_t camera,
                             std::size_t frame) {
  const double t = site.frame_times.at(frame);
  const double blur = site.scenario.appearance.motion_blur_exposure_s;
  const SE3 pose = site.cameraPose(camera, t);
  if (blur <= 0) return renderer.render(camera, pose, frame);
  const SE3 pose_end = site.cameraPose(camera, t + blur);
  return renderer.render(camera, pose, frame, &pose_end);
}

}  // namespace

SiteFrames::SiteFrames(const SimulatedSite& site, const RenderOptions& options)
    : site_(site),
      renderer_(site.model, site.rig.rig.cameras, site.scenario.appearance, site.scenario.seed, options) {
  for (const TexturelessInterval& plain : site.scenario.faults.textureless) {
    AppearanceParams appearance = site.scenario.appearance;
    appearance.texture_contrast = plain.contrast;
    plain_renderers_.push_back(
        std::make_unique<SiteRenderer>(site.model, site.rig.rig.cameras, appearance, site.scenario.seed, options));
  }
}

double SiteFrames::sinceStart(std::size_t frame) const {
  return site_.frame_times.at(frame) - site_.frame_times.front();
}

bool SiteFrames::dark(std::size_t frame) const {
  double brightness = 1.0;
  return site_.scenario.faults.isDark(sinceStart(frame), &brightness);
}

RenderedView SiteFrames::render(std::size_t camera, std::size_t frame) const {
  const FaultParams& faults = site_.scenario.faults;
  const double since_start = sinceStart(frame);
  const TexturelessInterval* plain = faults.texturelessAt(since_start);
  const SiteRenderer& renderer =
      plain ? *plain_renderers_[static_cast<std::size_t>(plain - faults.textureless.data())] : renderer_;
  RenderedView view = renderSiteFrame(site_, renderer, camera, frame);
  double brightness = 1.0;
  if (faults.isDark(since_start, &brightness)) view.image.convertTo(view.image, -1, brightness);
  return view;
}

}  // namespace mvp::sim
