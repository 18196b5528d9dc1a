#pragma once
// Frame f of camera c of a simulated site, rendered exactly as the dataset writer renders it (the pose at
// the frame's stamp, motion blur over the exposure, the frame index as noise seed): shared by
// `mvp_slam simulate` and the `simulator` pipeline source, so both produce the same images.
#include <cstddef>

#include "sim/simulated_site.hpp"
#include "sim/site_renderer.hpp"

namespace mvp::sim {

RenderedView renderSiteFrame(const SimulatedSite& site, const SiteRenderer& renderer, std::size_t camera,
                             std::size_t frame);

}  // namespace mvp::sim
