// `mvp_slam floorplan`: loads a plan (PNG or DXF), optionally registers a DXF to its raster, and writes the
// canonical faces (faces.json) and an overlay picture for visual checks.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <optional>

#include "core/error.hpp"
#include "core/io/json_file.hpp"
#include "floorplan/face_agreement.hpp"
#include "floorplan/faces_json.hpp"
#include "floorplan/floor_plan_loader.hpp"
#include "floorplan/geojson.hpp"
#include "floorplan/overlay.hpp"
#include "floorplan/raster_plan_loader.hpp"
#include "floorplan/plan_registration_pipeline.hpp"
#include "tools/commands.hpp"

namespace mvp::tools {
namespace {

struct FloorplanOptions {
  std::string plan;
  std::string register_raster;
  std::string out;
  std::string overlay;
  std::string geojson;
};

int runFloorplan(const FloorplanOptions& options) {
  const FloorPlan plan = loadFloorPlan(options.plan);
  std::vector<WallFace> faces = plan.faces;
  std::optional<RegistrationSummary> summary;
  const FloorPlan* background = &plan;
  std::optional<FloorPlan> raster;
  if (!options.register_raster.empty()) {
    raster = loadRasterPlan(options.register_raster);
    const RegisteredPlan registered = registerCadPlan(plan, *raster);
    faces = registered.faces;
    summary = registered.summary();
    const FaceAgreement agreement = faceAgreement(faces, raster->faces, 0.05);
    spdlog::info("registered to {}: dx {:.3f} m, dy {:.3f} m, dyaw {:.3f} deg, overlap {:.3f}; "
                 "{:.1f}% of {:.1f} m of faces within 5 cm of a raster face",
                 options.register_raster, summary->dx_m, summary->dy_m, summary->dyaw_deg, summary->overlap,
                 100.0 * agreement.fraction_within, agreement.length_m);
    background = &*raster;
  }
  int counts[3] = {0, 0, 0};
  for (const auto& f : faces) ++counts[static_cast<int>(f.wall_class)];
  spdlog::info("{}: {} faces ({} exterior, {} interior, {} column), {:.1f} m", options.plan, faces.size(), counts[0],
               counts[1], counts[2], totalLength(faces));
  const nlohmann::json doc = facesToJson(faces, summary);
  if (options.out.empty()) {
    std::printf("%s\n", doc.dump(1).c_str());
  } else {
    writeJsonFile(options.out, doc);
  }
  if (!options.overlay.empty()) writeFaceOverlay(options.overlay, *background, faces);
  if (!options.geojson.empty()) {
    if (!background->georeference) {
      throw Error(options.plan, "georeference", "--geojson needs a georeference in the plan's sidecar YAML");
    }
    writeJsonFile(options.geojson, facesToGeoJson(faces, *background->georeference));
  }
  return 0;
}

}  // namespace

Command addFloorplanCommand(CLI::App& app) {
  auto* command = app.add_subcommand("floorplan", "load, register and canonicalize a floor plan: writes faces.json");
  auto options = std::make_shared<FloorplanOptions>();
  command->add_option("--plan", options->plan, "plan file: raster .png or CAD .dxf")->required();
  command->add_option("--register", options->register_raster, "raster .png to register the (DXF) plan to");
  command->add_option("--out", options->out, "faces.json to write (stdout without it)");
  command->add_option("--overlay", options->overlay, "PNG of the faces over the raster");
  command->add_option("--geojson", options->geojson, "GeoJSON of the faces (needs a georeferenced sidecar)");
  return {command, [options] { return runFloorplan(*options); }};
}

}  // namespace mvp::tools
