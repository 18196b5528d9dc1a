#pragma once
// Frame f of camera c of a simulated site, rendered exactly as the dataset writer renders it (the pose at
// the frame's stamp, motion blur over the exposure, the frame index as noise seed, the scenario's faults):
// shared by `mvp_slam simulate`, the site digest and the `simulator` pipeline source, so all three make the
// same images.
#include <cstddef>
#include <memory>
#include <vector>

#include "sim/simulated_site.hpp"
#include "sim/site_renderer.hpp"

namespace mvp::sim {

// The site's frames with the scenario's faults: a dark interval dims the image, a textureless interval
// renders with the surfaces' texture contrast turned down (a renderer of its own per interval).
class SiteFrames {
 public:
  SiteFrames(const SimulatedSite& site, const RenderOptions& options);

  RenderedView render(std::size_t camera, std::size_t frame) const;
  // Whether frame `frame` lies in a dark interval (its walls do not count as seen).
  bool dark(std::size_t frame) const;

 private:
  double sinceStart(std::size_t frame) const;  // seconds from the first frame, the faults' time base

  const SimulatedSite& site_;
  SiteRenderer renderer_;
  std::vector<std::unique_ptr<SiteRenderer>> plain_renderers_;  // one per textureless interval
};

}  // namespace mvp::sim
