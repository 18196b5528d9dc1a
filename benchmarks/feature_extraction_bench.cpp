// ORB extraction on demo frames at 736x720 (the simulator's default half resolution): one item = one
// image of one camera, with the default budget of 1000 features per camera.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "frontend/features/orb_extractor.hpp"
#include "sim/scenario.hpp"
#include "sim/simulated_site.hpp"
#include "sim/site_renderer.hpp"

namespace {

struct DemoImages {
  mvp::Rig rig;
  std::vector<std::pair<int, cv::Mat>> images;  // (camera, image)
};

// Run from the project root (scripts/run_benchmarks.sh does), so the demo scenario is found.
const DemoImages& demoImages() {
  static const DemoImages demo = [] {
    const std::string dir = (std::filesystem::temp_directory_path() / "mvp_feature_bench").string();
    std::filesystem::create_directories(dir);
    mvp::sim::Scenario scenario = mvp::sim::loadScenario("configs/scenarios/demo.yaml");
    scenario.rig.resolution_scale = 0.5;
    const mvp::sim::SimulatedSite site = mvp::sim::buildSimulatedSite(scenario, dir);
    const mvp::sim::SiteRenderer renderer(site.model, site.rig.rig.cameras, scenario.appearance, scenario.seed);
    DemoImages d;
    d.rig = site.rig.rig;
    for (std::size_t f = 30; f < site.frame_times.size(); f += 60) {
      for (int c = 0; c < 2; ++c) {
        d.images.emplace_back(c, renderer.render(c, site.cameraPose(c, site.frame_times[f]), f).image);
      }
    }
    return d;
  }();
  return demo;
}

void BM_ExtractOrb736x720(benchmark::State& state) {
  const DemoImages& d = demoImages();
  const mvp::OrbExtractor extractor;
  std::size_t i = 0, features = 0;
  for (auto _ : state) {
    const auto& [camera, image] = d.images[i++ % d.images.size()];
    const mvp::CameraFeatures f = extractor.extract(image, d.rig.camera(camera), camera);
    features += f.size();
    benchmark::DoNotOptimize(f.descriptors.data);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["features_per_image"] = static_cast<double>(features) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ExtractOrb736x720)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
