// Drift-aware association: the cost of associating one wall against a real plan, and the sequence checks
// (precision/recall under ~1% drift, see docs/floorplan.md) on two kinds of walls: plan-derived ones along
// the Hilti reference trajectories (benchmarks/results/association.{json,md}) and the simulator's as-built
// walls of its scenarios (association_simulated.{json,md}). Paths are relative to the working directory,
// which scripts/run_benchmarks.sh sets to the project root; run them alone with
//   build/bin/mvp_bench --benchmark_filter=Association
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "core/io/json_file.hpp"
#include "core/io/tum.hpp"
#include "floorplan/association_sequence_check.hpp"
#include "floorplan/raster_plan_loader.hpp"
#include "sim/scenario.hpp"
#include "sim/simulated_site.hpp"
#include "sim/walls_ground_truth.hpp"

namespace {

std::string scratch() { return (std::filesystem::temp_directory_path() / "mvp_association_bench").string(); }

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
  v.name = "all_faces", v.description = "faces looking into a cavity stay candidates (cavity_width_m 0)";
  v.params.cavity_width_m = 0.0;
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
  v = out.front();
  v.name = "hidden_faces_compete", v.description = "a face hidden behind the best one is a rival (before 2026-12-23)";
  v.params.hidden_faces_compete = true;
  out.push_back(v);
  v.name = "hidden_faces_compete_3pct", v.description = "the same with 3% drift";
  v.options.drift_fraction = 0.03;
  out.push_back(v);
  v = out.front();
  v.name = "partition_guard", v.description = "walls nearer an opposed face up to 0.5 m behind the best refused";
  v.params.max_partition_m = 0.5;
  out.push_back(v);
  v.name = "partition_guard_3pct", v.description = "the same with 3% drift";
  v.options.drift_fraction = 0.03;
  out.push_back(v);
  return out;
}

constexpr int kSeeds = 2;

// One sequence check: a site seen along a trajectory, with the drift's seed.
struct CheckRun {
  std::string name;  // the sequence, reported per run
  const mvp::FloorPlan* plan;
  mvp::SequenceSite site;
  std::vector<mvp::TrajectorySample> samples;
  std::uint32_t seed;
};

std::vector<mvp::TrajectorySample> planPositions(const std::vector<mvp::StampedPose>& poses) {
  std::vector<mvp::TrajectorySample> samples;
  for (const auto& pose : poses) samples.push_back({pose.t, pose.pose.translation().head<2>()});
  return samples;
}

// Every variant over every run: a markdown table (one row per variant) and the JSON with per-run numbers.
// Returns the default variant's total.
mvp::SequenceCheckResult runVariants(const std::vector<CheckRun>& runs, std::ostringstream& md, nlohmann::json& doc) {
  md << "| variant | detected | accepted | correct | precision | recall | max drift (m) | description |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  mvp::SequenceCheckResult headline;
  for (const auto& variant : variants()) {
    mvp::SequenceCheckResult total;
    std::map<std::string, mvp::SequenceCheckResult> by_name;
    for (const CheckRun& run : runs) {
      mvp::SequenceCheckOptions options = variant.options;
      options.seed = run.seed;
      const auto result = mvp::runAssociationSequenceCheck(*run.plan, run.site, run.samples, variant.params, options);
      by_name[run.name].add(result);
      total.add(result);
    }
    nlohmann::json per_run = nlohmann::json::array();
    for (const auto& [name, r] : by_name) {
      per_run.push_back({{"run", name}, {"detected", r.detected}, {"accepted", r.accepted}, {"correct", r.correct},
                         {"precision", r.precision()}, {"recall", r.recall()}, {"max_drift_m", r.max_drift_m}});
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
  return headline;
}

void recordResults(benchmark::State& state, const mvp::SequenceCheckResult& headline, const std::string& stem,
                   const nlohmann::json& doc, const std::string& md) {
  state.counters["precision"] = headline.precision();
  state.counters["recall"] = headline.recall();
  state.counters["detected"] = headline.detected;
  if (std::filesystem::is_directory("benchmarks/results")) {
    mvp::writeJsonFile("benchmarks/results/" + stem + ".json", doc);
    mvp::writeTextFileAtomically("benchmarks/results/" + stem + ".md", md);
  }
}

void BM_AssociationPlanDerivedWalls(benchmark::State& state) {
  std::map<std::string, mvp::FloorPlan> plans;
  std::vector<std::pair<const Sequence*, std::vector<mvp::TrajectorySample>>> sequences;
  for (const auto& seq : kSequences) {
    const std::string gt = sharedData("hilti2026/groundtruth/" + seq.run + ".txt");
    const std::string png = sharedData("hilti2026/floorplans/masks_with_windows/" + seq.plan_file);
    if (gt.empty() || png.empty()) {
      state.SkipWithError("../shared/data/hilti2026 not found (set MVP_SHARED_DATA)");
      return;
    }
    if (!plans.count(seq.plan_file)) plans.emplace(seq.plan_file, mvp::loadRasterPlan(png));
    sequences.emplace_back(&seq, planPositions(mvp::readTum(gt)));
  }
  std::vector<CheckRun> runs;
  for (const auto& [seq, samples] : sequences) {
    const mvp::FloorPlan& plan = plans.at(seq->plan_file);
    for (int seed = 1; seed <= kSeeds; ++seed) {
      runs.push_back({seq->run, &plan, mvp::planDerivedSite(plan), samples, static_cast<std::uint32_t>(seed)});
    }
  }
  nlohmann::json doc;
  doc["note"] = "detected walls are plan faces visible from the reference trajectory (plan-derived), perturbed by "
                "drawn as-built offsets, fit noise and random-walk drift; see association_simulated for the "
                "simulator's as-built walls";
  std::ostringstream md;
  md << "# Drift-aware association on the Hilti reference trajectories, plan-derived walls\n\n"
     << "Detected walls = plan faces (masks_with_windows) visible from the LiDAR reference trajectory within the "
        "0.5-6 m depth band (2D ray casting), as-built offset N(0, 3 cm) / N(0, 0.3 deg), fit noise N(0, 2 cm) / "
        "N(0, 1 deg), random-walk drift ~1% of distance travelled; "
     << kSeeds << " seeds x 3 runs per variant. The simulator's as-built walls: association_simulated.md.\n\n";
  mvp::SequenceCheckResult headline;
  for (auto _ : state) headline = runVariants(runs, md, doc);
  recordResults(state, headline, "association", doc, md.str());
}
BENCHMARK(BM_AssociationPlanDerivedWalls)->Iterations(1)->Unit(benchmark::kSecond);

// The simulator's scenarios (replays of the three reference runs, tours on three more plans, the demo):
// the as-built site of each seed (unbuilt walls, offsets, door cuts) and its walls_gt.json walls.
const char* const kSimulatedScenarios[] = {"floor_1-2025-05-05", "floor_2-2025-05-05", "floor_2-2025-10-28",
                                           "tour_floor_EG", "tour_floor_4", "tour_floor_UG1", "demo"};

void BM_AssociationSimulatorWalls(benchmark::State& state) {
  if (sharedData("hilti2026/groundtruth").empty()) {
    state.SkipWithError("../shared/data/hilti2026 not found (set MVP_SHARED_DATA)");
    return;
  }
  std::vector<std::unique_ptr<mvp::sim::SimulatedSite>> sites;
  std::vector<CheckRun> runs;
  nlohmann::json walls_per_site = nlohmann::json::array();
  for (const char* name : kSimulatedScenarios) {
    mvp::sim::Scenario scenario = mvp::sim::loadScenario(std::string("configs/scenarios/") + name + ".yaml");
    for (int seed = 1; seed <= kSeeds; ++seed) {
      scenario.seed = static_cast<std::uint64_t>(seed);
      const std::string work = scratch() + "/" + name + "-" + std::to_string(seed);
      std::filesystem::create_directories(work);
      sites.push_back(std::make_unique<mvp::sim::SimulatedSite>(mvp::sim::buildSimulatedSite(scenario, work)));
      const mvp::sim::SimulatedSite& site = *sites.back();
      const nlohmann::json walls_gt =
          mvp::sim::wallsGroundTruth(site.planned, site.as_built, site.model, mvp::sim::WallVisibility{});
      runs.push_back({name, &site.planned, mvp::simulatedSite(site.planned, site.as_built, walls_gt, name),
                      planPositions(site.groundTruth()), static_cast<std::uint32_t>(seed)});
      walls_per_site.push_back({{"scenario", name}, {"seed", seed}, {"planned_faces", site.planned.faces.size()},
                                {"built_faces", walls_gt["walls"].size()}, {"removed_faces", site.removed_faces},
                                {"offset_faces", site.offset_faces}, {"doors", site.doors.size()}});
    }
  }
  nlohmann::json doc;
  doc["note"] = "detected walls are the simulator's as-built walls (walls_gt.json of each scenario and seed) seen "
                "from the simulated trajectory by 2D ray casting on the as-built raster; fit noise and random-walk "
                "drift as in association.md, no drawn as-built deviation (the site has its own)";
  doc["sites"] = walls_per_site;
  std::ostringstream md;
  md << "# Drift-aware association on the simulator's as-built walls\n\n"
     << "Scenarios: the three replays, the tours on floor_EG, floor_4 and floor_UG1, and the demo site; "
     << kSeeds << " seeds each (the seed changes the as-built site: which planned walls are missing, which are "
        "offset, and the drift). Detected walls = walls_gt.json walls seen within the 0.5-6 m band (2D ray casting on "
        "the as-built raster, door cuts included), fit noise N(0, 2 cm) / N(0, 1 deg), random-walk drift ~1% of "
        "distance travelled. `build/bin/mvp_bench --benchmark_filter=AssociationSimulatorWalls`.\n\n";
  mvp::SequenceCheckResult headline;
  for (auto _ : state) headline = runVariants(runs, md, doc);
  recordResults(state, headline, "association_simulated", doc, md.str());
}
BENCHMARK(BM_AssociationSimulatorWalls)->Iterations(1)->Unit(benchmark::kSecond);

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
