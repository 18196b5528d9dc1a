// Rendering throughput of the simulator at the default settings (736x720 per camera, textures, labels with
// label noise, no motion blur): one item = one image pair of the rig. With and without writing the PNGs.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "sim/dataset_writer.hpp"
#include "sim/scenario.hpp"
#include "sim/simulated_site.hpp"
#include "sim/site_renderer.hpp"

namespace {

// Run from the project root (scripts/run_benchmarks.sh does), so the demo scenario is found.
std::string scratch() { return (std::filesystem::temp_directory_path() / "mvp_render_bench").string(); }

struct DemoSite {
  std::unique_ptr<mvp::sim::SimulatedSite> site;
  std::unique_ptr<mvp::sim::SiteRenderer> renderer;
};

DemoSite& demoSite() {
  static DemoSite demo = [] {
    DemoSite d;
    const std::string dir = scratch();
    std::filesystem::create_directories(dir);
    mvp::sim::Scenario scenario = mvp::sim::loadScenario("configs/scenarios/demo.yaml");
    d.site = std::make_unique<mvp::sim::SimulatedSite>(mvp::sim::buildSimulatedSite(scenario, dir));
    d.renderer = std::make_unique<mvp::sim::SiteRenderer>(d.site->model, d.site->rig.rig.cameras,
                                                          scenario.appearance, scenario.seed);
    return d;
  }();
  return demo;
}

void BM_RenderImagePair(benchmark::State& state) {
  DemoSite& d = demoSite();
  std::size_t f = 0;
  for (auto _ : state) {
    const double t = d.site->frame_times[(f++ * 7) % d.site->frame_times.size()];
    for (std::size_t c = 0; c < 2; ++c) benchmark::DoNotOptimize(d.renderer->render(c, d.site->cameraPose(c, t), f));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_RenderImagePair)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->MinTime(3.0);

void BM_RenderAndWriteImagePair(benchmark::State& state) {
  DemoSite& d = demoSite();
  const mvp::sim::DatasetWriter writer(scratch() + "/dataset", 2);
  std::size_t f = 0;
  for (auto _ : state) {
    const double t = d.site->frame_times[(f++ * 7) % d.site->frame_times.size()];
    for (std::size_t c = 0; c < 2; ++c) {
      const mvp::sim::RenderedView view = d.renderer->render(c, d.site->cameraPose(c, t), f);
      writer.writeFrame(c, mvp::sim::toNanoseconds(t), view.image, view.labels);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_RenderAndWriteImagePair)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->MinTime(3.0);

}  // namespace
