#include "floorplan/dxf_plan_loader.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <cmath>
#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.hpp"
#include "floorplan/canonicalize.hpp"
#include "floorplan/dxf_prescan.hpp"
#include "floorplan/dxf_reader.hpp"
#include "floorplan/wall_classifier.hpp"

namespace mvp {
namespace {

struct WallGeometry {
  LayerRole role;
  std::vector<Eigen::Vector2d> points;  // metres
  bool closed;
};

// Entity types that carry wall outlines; others on a wall layer (hatches, text) are not geometry we use.
void checkWallLayerEntities(const DxfPrescan& scan, const LayerTable& table, const std::string& source) {
  for (const auto& entity : scan.entities) {
    if (table.roleOf(entity.layer) == LayerRole::Ignore) continue;
    if (entity.type == "SPLINE" || entity.type == "ELLIPSE" || entity.type == "MLINE") {
      throw Error(source, lineLocation(entity.line), "unsupported " + entity.type + " on wall layer '" +
                                                         entity.layer + "' (explode it to polylines in the CAD)");
    }
  }
}

struct Drawn {
  FloorPlan plan;  // walls raster + transform
};

// Wall raster of the CAD geometry: every outline drawn one pixel wide, then each enclosed free region
// thin enough to be a wall body (its largest inscribed circle narrower than max_wall_thickness) filled.
// This does not depend on how the CAD closes its outlines (closed polylines, open ones meeting, lines).
Drawn drawWalls(const std::vector<WallGeometry>& walls, const DxfPlanOptions& options, const std::string& source) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  for (const auto& w : walls) {
    for (const auto& p : w.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  Drawn out;
  // Very large floors get a coarser raster rather than gigabytes of memory.
  const double margin = 1.0;
  const Eigen::Vector2d span = hi - lo + Eigen::Vector2d::Constant(2 * margin);
  out.plan.resolution_m = std::max(options.raster_resolution_m, span.maxCoeff() / 8000.0);
  out.plan.origin_m = lo - Eigen::Vector2d::Constant(margin);
  const int cols = static_cast<int>(std::ceil(span.x() / out.plan.resolution_m)) + 1;
  const int rows = static_cast<int>(std::ceil(span.y() / out.plan.resolution_m)) + 1;
  out.plan.source = source;
  out.plan.walls = cv::Mat(rows, cols, CV_8UC1, cv::Scalar(0));
  constexpr int kShift = 4;  // sub-pixel vertex precision for OpenCV drawing
  for (const WallGeometry& w : walls) {
    std::vector<cv::Point> pts;
    for (const auto& p : w.points) {
      const Eigen::Vector2d px = out.plan.planToPixel(p) * (1 << kShift);
      pts.emplace_back(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
    }
    const std::vector<std::vector<cv::Point>> poly{pts};
    cv::polylines(out.plan.walls, poly, w.closed, 255, 1, cv::LINE_8, kShift);
  }
  // 8-connected outlines seal 4-connected regions.
  cv::Mat free_mask = out.plan.walls == 0, regions, distance;
  const int count = cv::connectedComponents(free_mask, regions, 4, CV_32S);
  cv::distanceTransform(free_mask, distance, cv::DIST_L2, cv::DIST_MASK_3);
  std::vector<float> inscribed(count, 0.0f);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int id = regions.at<int>(r, c);
      if (id == 0) continue;
      inscribed[id] = std::max(inscribed[id], distance.at<float>(r, c));
    }
  }
  const double max_radius_px = 0.5 * options.max_wall_thickness_m / out.plan.resolution_m;
  std::vector<unsigned char> fill(count, 0);
  for (int id = 1; id < count; ++id) fill[id] = inscribed[id] <= max_radius_px;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (fill[regions.at<int>(r, c)]) out.plan.walls.at<unsigned char>(r, c) = 255;
    }
  }
  return out;
}

bool freeAt(const FloorPlan& plan, const Eigen::Vector2d& p) {
  const auto px = plan.pixelAt(p);
  return px && plan.walls.at<unsigned char>(*px) == 0;
}

// Distance from `p` along `dir` to the first wall pixel, starting at `from`; infinity beyond `limit`.
double distanceToWall(const FloorPlan& plan, const Eigen::Vector2d& p, const Eigen::Vector2d& dir, double from,
                      double limit) {
  for (double d = from; d <= limit; d += plan.resolution_m) {
    if (!freeAt(plan, p + d * dir)) return d;
  }
  return std::numeric_limits<double>::infinity();
}

// Splits one CAD segment into runs by which side is free and emits a face per free side. Where both
// sides are free (an outline left open, e.g. at a window opening), the nearer parallel outline within
// a wall thickness marks the wall body; with none, the segment is a lone line wall with two faces.
void segmentFaces(const Eigen::Vector2d& a, const Eigen::Vector2d& b, WallClass wall_class, const Drawn& drawn,
                  const DxfPlanOptions& options, std::vector<WallFace>& faces) {
  const double len = (b - a).norm();
  if (len < 1e-6) return;
  const Eigen::Vector2d dir = (b - a) / len;
  const Eigen::Vector2d left(-dir.y(), dir.x());
  const double probe = options.side_probe_m, reach = options.max_wall_thickness_m;
  const int n = std::max(1, static_cast<int>(std::ceil(len / drawn.plan.resolution_m)));
  auto sideState = [&](int i) {
    const Eigen::Vector2d p = a + dir * (len * (i + 0.5) / n);
    const int state = (freeAt(drawn.plan, p + probe * left) ? 1 : 0) | (freeAt(drawn.plan, p - probe * left) ? 2 : 0);
    if (state != 3) return state;
    const double to_left = distanceToWall(drawn.plan, p, left, probe, reach);
    const double to_right = distanceToWall(drawn.plan, p, -left, probe, reach);
    if (std::isinf(to_left) && std::isinf(to_right)) return 3;
    return to_left < to_right ? 2 : 1;
  };
  auto emit = [&](int i0, int i1, int state) {
    for (int side : {1, 2}) {
      if (!(state & side)) continue;
      WallFace face;
      face.wall_class = wall_class;
      face.p0 = a + dir * (len * i0 / n);
      face.p1 = a + dir * (len * i1 / n);
      face.normal = side == 1 ? left : Eigen::Vector2d(-left);
      faces.push_back(face);
    }
  };
  int run_start = 0, run_state = sideState(0);
  for (int i = 1; i <= n; ++i) {
    const int state = i < n ? sideState(i) : -1;
    if (state == run_state) continue;
    emit(run_start, i, run_state);
    run_start = i;
    run_state = state;
  }
}

WallClass classOfRole(LayerRole role) {
  switch (role) {
    case LayerRole::Exterior: return WallClass::Exterior;
    case LayerRole::Column: return WallClass::Column;
    default: return WallClass::Interior;
  }
}

}  // namespace

double insunitsToMetres(int insunits, const std::string& source) {
  switch (insunits) {
    case 1: return 0.0254;  // inches
    case 2: return 0.3048;  // feet
    case 4: return 0.001;   // millimetres
    case 5: return 0.01;    // centimetres
    case 6: return 1.0;     // metres
    case 14: return 0.1;    // decimetres
    case 0:
    case -1:
      throw Error(source, "$INSUNITS", "the drawing states no units; set dxf_units (m, cm, mm, ...) in the sidecar YAML");
    default:
      throw Error(source, "$INSUNITS", "units code " + std::to_string(insunits) +
                                           " is not a floor-plan unit (expected m, dm, cm, mm, in or ft)");
  }
}

FloorPlan dxfPlanFromText(const std::string& text, const std::string& source, const PlanSidecar& sidecar,
                          const DxfPlanOptions& options) {
  const DxfPrescan scan = prescanDxf(text, source);
  const double unit = sidecar.dxf_unit_m ? *sidecar.dxf_unit_m : insunitsToMetres(scan.insunits, source);
  const LayerTable table = sidecar.layers ? *sidecar.layers : LayerTable::builtinDefault();
  checkWallLayerEntities(scan, table, source);

  DxfReadOptions read_options;
  read_options.arc_tolerance = options.arc_tolerance_m / unit;
  std::vector<WallGeometry> walls;
  for (auto& polyline : readDxfPolylines(text, source, read_options)) {
    const LayerRole role = table.roleOf(polyline.layer);
    if (role == LayerRole::Ignore || polyline.points.size() < 2) continue;
    WallGeometry w{role, {}, polyline.closed};
    for (const auto& p : polyline.points) w.points.push_back(p * unit);
    walls.push_back(std::move(w));
  }
  if (walls.empty()) {
    std::string names;
    for (const auto& layer : scan.layers) names += (names.empty() ? "" : ", ") + ("'" + layer + "'");
    throw Error(source, "layers", "no geometry on any wall layer (layers present: " + (names.empty() ? "none" : names) +
                                      "); map the wall layers in the sidecar YAML's layers table");
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  for (const auto& w : walls) {
    for (const auto& p : w.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent <= options.max_extent_m) || extent < options.min_extent_m) {
    std::ostringstream reason;
    reason << "wall extent " << extent << " m is absurd for a floor (units: " << unit << " m per drawing unit)";
    throw Error(source, "$INSUNITS", reason.str());
  }

  Drawn drawn = drawWalls(walls, options, source);
  std::vector<WallFace> faces;
  std::optional<WallClassifier> classifier;  // only for `wall` layers, whose kind the CAD does not say
  for (const auto& w : walls) {
    const std::size_t first = faces.size();
    const std::size_t edges = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t i = 0; i < edges; ++i) {
      segmentFaces(w.points[i], w.points[(i + 1) % w.points.size()], classOfRole(w.role), drawn, options, faces);
    }
    if (w.role != LayerRole::Wall) continue;
    if (!classifier) classifier.emplace(drawn.plan);
    for (std::size_t i = first; i < faces.size(); ++i) faces[i].wall_class = classifier->classify(faces[i]);
  }
  CanonicalizeOptions canonical;
  canonical.min_face_length_m = options.min_face_length_m;
  drawn.plan.faces = canonicalizeFaces(std::move(faces), canonical);
  if (drawn.plan.faces.empty()) throw Error(source, "layers", "the wall layers hold no wall face of a usable length");
  drawn.plan.georeference = sidecar.georeference;
  spdlog::debug("{}: {} DXF wall faces, {:.1f} m in total", source, drawn.plan.faces.size(), totalLength(drawn.plan.faces));
  return std::move(drawn.plan);
}

FloorPlan loadDxfPlan(const std::string& dxf_path, const DxfPlanOptions& options) {
  std::ifstream in(dxf_path, std::ios::binary);
  if (!in) throw Error(dxf_path, "", "cannot open the file");
  std::ostringstream content;
  content << in.rdbuf();
  return dxfPlanFromText(content.str(), dxf_path, loadSidecarFor(dxf_path), options);
}

}  // namespace mvp
