#pragma once
// Images of the demo scenario rendered on the fly at a small resolution, for the feature tests: the site
// is built once per test program (a second or two) and each view renders in a fraction of a second.
#include <filesystem>
#include <memory>

#include "sim/scenario.hpp"
#include "sim/simulated_site.hpp"
#include "sim/site_renderer.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp::test {

struct RenderedDemo {
  std::unique_ptr<sim::SimulatedSite> site;
  std::unique_ptr<sim::SiteRenderer> renderer;

  const Rig& rig() const { return site->rig.rig; }
  // Camera `camera` at the demo's frame `frame`; `noise_seed` varies the sensor noise only.
  cv::Mat image(std::size_t camera, std::size_t frame, std::uint64_t noise_seed = 0) const {
    return renderer->render(camera, site->cameraPose(camera, site->frame_times[frame]), noise_seed).image;
  }
};

// resolution_scale 0.3 of the demo rig: 442 x 432 pixels.
inline const RenderedDemo& renderedDemo() {
  static const RenderedDemo demo = [] {
    sim::Scenario scenario = sim::loadScenario(std::string(MVP_SOURCE_DIR) + "/configs/scenarios/demo.yaml");
    scenario.rig.resolution_scale = 0.3;
    scenario.duration_s = 8.0;
    // The site's plan files are written here; ctest runs tests of one binary in parallel processes, so each
    // process needs its own folder.
    const std::filesystem::path dir = test::scratchDir();
    RenderedDemo d;
    d.site = std::make_unique<sim::SimulatedSite>(sim::buildSimulatedSite(scenario, dir.string()));
    sim::RenderOptions options;
    options.threads = 2;
    d.renderer = std::make_unique<sim::SiteRenderer>(d.site->model, d.site->rig.rig.cameras, scenario.appearance,
                                                     scenario.seed, options);
    return d;
  }();
  return demo;
}

}  // namespace mvp::test
