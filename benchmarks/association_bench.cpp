// Drift-aware association: the cost of associating one wall against a real plan, and the simulated-
// sequence check (precision/recall on the Hilti reference trajectories through their real plans, with
// plan-derived walls, as-built offsets and ~1% drift; see docs/floorplan.md). The sequence check writes
// benchmarks/results/association.{json,md} (relative to the working directory, which
// scripts/run_benchmarks.sh sets to the project root); run it alone with
//   build/bin/mvp_bench --benchmark_filter=Association
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/json_file.hpp"
#include "core/io/tum.hpp"
#include "floorplan/association_sequence_check.hpp"
#include "floorplan/raster_plan_loader.hpp"

namespace {

std::string sharedData(const std::string& relative) {
  const char* env = std::getenv("MVP_SHARED_DATA");
  const std::filesystem::path root = env ? env : std::filesystem::path("../shared/data");
  const auto path = root / relative;
  return std::filesystem::exists(path) ? path.string() : std::string();
}

struct Sequence {
  std::string run, plan_file;
};
const Sequence kSequences[] = {{"floor_1_2025-05-05_run_1", "floor_1.png"},
                               {"floor_2_2025-05-05_run_1", "floor_2.png"},
                               {"floor_2_2025-10-28_run_1", "floor_2.png"}};

struct Variant {
  std::string name, description;
  mvp::AssociationParams params;
  mvp::SequenceCheckOptions options;
};

std::vector<Variant> variants() {
  std::vector<Variant> out;
  const mvp::AssociationParams base;
  const mvp::SequenceCheckOptions opts;
  out.push_back({"default", "paper values + our choices (docs/parameters.md)", base, opts});
  auto v = out.back();
  v.name = "no_competitor_check", v.description = "same-class competitor test off";
  v.params.competitor_distance_m = 0.0, v.params.competitor_distance_ratio = 0.0;
  out.push_back(v);
  v = out.front();
  v.name = "loose_ceilings", v.description = "class ceilings doubled";
  v.params.ceiling_exterior *= 2, v.params.ceiling_interior *= 2, v.params.ceiling_column *= 2;
  out.push_back(v);
  v = out.front();
  v.name = "l_starts_at_l_min", v.description = "l starts at 15 m instead of 0 at the initial pose";
  v.params.initial_length_m = 15.0;
  out.push_back(v);
  v = out.front();
  v.name = "no_correction", v.description = "accepted matches do not correct the drift (pure 1% drift)";
  v.options.correct_on_accept = false;
  out.push_back(v);
  v = out.front();
  v.name = "drift_3pct", v.description = "3% drift instead of 1%";
  v.options.drift_fraction = 0.03;
  out.push_back(v);
  return out;
}

constexpr int kSeeds = 2;

void BM_AssociationSimulatedSequences(benchmark::State& state) {
  std::map<std::string, mvp::FloorPlan> plans;
  std::vector<std::pair<const Sequence*, std::vector<mvp::TrajectorySample>>> runs;
  for (const auto& seq : kSequences) {
    const std::string gt = sharedData("hilti2026/groundtruth/" + seq.run + ".txt");
    const std::string png = sharedData("hilti2026/floorplans/masks_with_windows/" + seq.plan_file);
    if (gt.empty() || png.empty()) {
      state.SkipWithError("../shared/data/hilti2026 not found (set MVP_SHARED_DATA)");
      return;
    }
    if (!plans.count(seq.plan_file)) plans.emplace(seq.plan_file, mvp::loadRasterPlan(png));
    std::vector<mvp::TrajectorySample> samples;
    for (const auto& pose : mvp::readTum(gt)) samples.push_back({pose.t, pose.pose.translation().head<2>()});
    runs.emplace_back(&seq, std::move(samples));
  }
  nlohmann::json doc;
  doc["note"] = "detected walls are plan faces visible from the reference trajectory (plan-derived) until the "
                "simulator's walls_gt.json exists; perturbed by as-built offsets, fit noise and random-walk drift";
  std::ostringstream md;
  md << "# Drift-aware association on the Hilti reference trajectories\n\n"
     << "Detected walls = plan faces (masks_with_windows) visible from the LiDAR reference trajectory within the "
        "0.5-6 m depth band (2D ray casting), as-built offset N(0, 3 cm) / N(0, 0.3 deg), fit noise N(0, 2 cm) / "
        "N(0, 1 deg), random-walk drift ~1% of distance travelled; "
     << kSeeds << " seeds x 3 runs per variant. Plan-derived walls until the simulator's walls_gt.json exists.\n\n"
     << "| variant | detected | accepted | correct | precision | recall | max drift (m) | description |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  mvp::SequenceCheckResult headline;
  for (auto _ : state) {
    for (const auto& variant : variants()) {
      mvp::SequenceCheckResult total;
      nlohmann::json per_run = nlohmann::json::array();
      for (const auto& [seq, samples] : runs) {
        mvp::SequenceCheckResult run_total;
        for (int seed = 1; seed <= kSeeds; ++seed) {
          mvp::SequenceCheckOptions options = variant.options;
          options.seed = static_cast<std::uint32_t>(seed);
          run_total.add(mvp::runAssociationSequenceCheck(plans.at(seq->plan_file), samples, variant.params, options));
        }
        per_run.push_back({{"run", seq->run}, {"detected", run_total.detected}, {"accepted", run_total.accepted},
                           {"correct", run_total.correct}, {"precision", run_total.precision()},
                           {"recall", run_total.recall()}, {"max_drift_m", run_total.max_drift_m}});
        total.add(run_total);
      }
      doc["variants"][variant.name] = {
          {"description", variant.description}, {"detected", total.detected}, {"accepted", total.accepted},
          {"correct", total.correct}, {"precision", total.precision()}, {"recall", total.recall()},
          {"rejected", {{"no_candidate", total.no_candidate}, {"above_ceiling", total.above_ceiling},
                        {"runner_up", total.runner_up}, {"same_class_competitor", total.competitor}}},
          {"max_drift_m", total.max_drift_m}, {"travelled_m", total.travelled_m}, {"runs", per_run}};
      char line[512];
      std::snprintf(line, sizeof line, "| %s | %d | %d | %d | %.3f | %.3f | %.2f | %s |\n", variant.name.c_str(),
                    total.detected, total.accepted, total.correct, total.precision(), total.recall(), total.max_drift_m,
                    variant.description.c_str());
      md << line;
      if (variant.name == "default") headline = total;
    }
  }
  state.counters["precision"] = headline.precision();
  state.counters["recall"] = headline.recall();
  state.counters["detected"] = headline.detected;
  if (std::filesystem::is_directory("benchmarks/results")) {
    mvp::writeJsonFile("benchmarks/results/association.json", doc);
    mvp::writeTextFileAtomically("benchmarks/results/association.md", md.str());
  }
}
BENCHMARK(BM_AssociationSimulatedSequences)->Iterations(1)->Unit(benchmark::kSecond);

void BM_AssociateOneWall(benchmark::State& state) {
  const std::string png = sharedData("hilti2026/floorplans/masks_with_windows/floor_1.png");
  if (png.empty()) {
    state.SkipWithError("../shared/data/hilti2026 not found");
    return;
  }
  static const mvp::FloorPlan plan = mvp::loadRasterPlan(png);
  const mvp::WallAssociator associator(mvp::AssociationParams{}, plan.faces);
  mvp::DetectedWall wall;
  wall.p0 = plan.faces[plan.faces.size() / 2].p0 + Eigen::Vector2d(0.1, 0.1);
  wall.p1 = plan.faces[plan.faces.size() / 2].p1 + Eigen::Vector2d(0.1, 0.1);
  wall.normal = plan.faces[plan.faces.size() / 2].normal;
  for (auto _ : state) benchmark::DoNotOptimize(associator.associate(wall, 20.0));
}
BENCHMARK(BM_AssociateOneWall);

}  // namespace
