#include "sim/site_generator.hpp"

#include <dxflib/dl_dxf.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/error.hpp"
#include "core/io/json_file.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

constexpr double kMargin_m = 2.0;       // free space around the building in the raster
constexpr double kResolution_m = 0.01;  // the Hilti raster convention

void addRect(GeneratedSite* site, double x0, double y0, double x1, double y1, GeneratedLayer layer) {
  site->solids.push_back({std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1), layer});
}

const char* layerName(GeneratedLayer layer) {
  switch (layer) {
    case GeneratedLayer::Exterior: return "exterior";
    case GeneratedLayer::Interior: return "interior";
    case GeneratedLayer::Column: return "column";
  }
  return "interior";
}

}  // namespace

GeneratedSite generateSite(const GeneratedSiteParams& p) {
  std::mt19937_64 rng(p.seed * 0x9e3779b97f4a7c15ULL + 11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  GeneratedSite site;
  const double W = p.width_m;
  const double D = p.depth_m;
  const double t = p.exterior_thickness_m;
  const double x0 = kMargin_m;
  const double y0 = kMargin_m;
  site.extent_x_m = W + 2 * kMargin_m;
  site.extent_y_m = D + 2 * kMargin_m;

  // Facade (windows are drawn closed, as on masks_with_windows plans), with 1.5 m windows every 3.6 m
  // along every side, kept 1.2 m from the corners.
  addRect(&site, x0, y0, x0 + W, y0 + t, GeneratedLayer::Exterior);
  addRect(&site, x0, y0 + D - t, x0 + W, y0 + D, GeneratedLayer::Exterior);
  addRect(&site, x0, y0, x0 + t, y0 + D, GeneratedLayer::Exterior);
  addRect(&site, x0 + W - t, y0, x0 + W, y0 + D, GeneratedLayer::Exterior);
  const double half_window = 0.75;
  for (double x = x0 + 1.8; x + half_window < x0 + W - 1.2; x += 3.6) {
    site.windows.push_back({x - half_window, y0, x + half_window, y0 + t, GeneratedLayer::Exterior});
    site.windows.push_back({x - half_window, y0 + D - t, x + half_window, y0 + D, GeneratedLayer::Exterior});
  }
  for (double y = y0 + 1.8; y + half_window < y0 + D - 1.2; y += 3.6) {
    site.windows.push_back({x0, y - half_window, x0 + t, y + half_window, GeneratedLayer::Exterior});
    site.windows.push_back({x0 + W - t, y - half_window, x0 + W, y + half_window, GeneratedLayer::Exterior});
  }

  // Corridor along x, off-centre, with rooms on both sides.
  const double corridor_y = y0 + D * (0.42 + 0.12 * uniform(rng));
  const double c0 = corridor_y - 0.5 * p.corridor_width_m;
  const double c1 = corridor_y + 0.5 * p.corridor_width_m;
  const double wt = p.interior_thickness_m;
  // Stair core: a thick-walled box at one end of the corridor, on the south side.
  const double core_x = x0 + t + 1.5 + uniform(rng) * 3.0;
  const double core_w = 3.2;
  const double core_d = std::min(6.0, c0 - y0 - t - 1.0);
  const double ct = 0.4;
  addRect(&site, core_x, c0 - wt - core_d, core_x + core_w, c0 - wt - core_d + ct, GeneratedLayer::Exterior);
  addRect(&site, core_x, c0 - wt - ct, core_x + core_w, c0 - wt, GeneratedLayer::Exterior);
  addRect(&site, core_x, c0 - wt - core_d, core_x + ct, c0 - wt, GeneratedLayer::Exterior);
  addRect(&site, core_x + core_w - ct, c0 - wt - core_d, core_x + core_w, c0 - wt, GeneratedLayer::Exterior);

  // Corridor walls, leaving an open hall in the middle third (a site floor is rarely fully partitioned).
  const double hall0 = x0 + W * (0.45 + 0.1 * uniform(rng));
  const double hall1 = hall0 + W * 0.2;
  for (const double y : {c0 - wt, c1}) {
    addRect(&site, x0 + t, y, hall0, y + wt, GeneratedLayer::Interior);
    addRect(&site, hall1, y, x0 + W - t, y + wt, GeneratedLayer::Interior);
  }
  // Partitions between rooms: random spacing on each side, outside the hall.
  for (int side = 0; side < 2; ++side) {
    const double ya = side == 0 ? y0 + t : c1 + wt;
    const double yb = side == 0 ? c0 - wt : y0 + D - t;
    double x = x0 + t + 3.0 + 2.5 * uniform(rng);
    while (x < x0 + W - t - 2.5) {
      const bool in_hall = x > hall0 - 0.5 && x < hall1 + 0.5;
      const bool in_core = side == 0 && x > core_x - 0.5 && x < core_x + core_w + 0.5;
      if (!in_hall && !in_core) addRect(&site, x, ya, x + wt, yb, GeneratedLayer::Interior);
      x += 3.6 + 3.6 * uniform(rng);
    }
  }
  // Column grid through the whole floor (in the hall and inside rooms alike), clear of the corridor walls.
  const double cs = p.column_size_m;
  for (double cx = x0 + p.column_spacing_m; cx < x0 + W - 1.0; cx += p.column_spacing_m) {
    for (double cy = y0 + p.column_spacing_m * 0.75; cy < y0 + D - 1.0; cy += p.column_spacing_m * 0.75) {
      if (std::abs(cy - c0) < 0.6 || std::abs(cy - c1) < 0.6) continue;
      addRect(&site, cx - cs / 2, cy - cs / 2, cx + cs / 2, cy + cs / 2, GeneratedLayer::Column);
    }
  }
  return site;
}

std::string writeGeneratedSite(const GeneratedSite& site, const std::string& dir, const std::string& stem) {
  fs::create_directories(dir);
  const int cols = static_cast<int>(std::lround(site.extent_x_m / kResolution_m));
  const int rows = static_cast<int>(std::lround(site.extent_y_m / kResolution_m));
  cv::Mat raster(rows, cols, CV_8UC1, cv::Scalar(255));
  // Pixel (col, row) has its centre at x = col * res, y = (rows - 1 - row) * res (origin bottom-left).
  for (const PlanRectangle& r : site.solids) {
    const int c0 = static_cast<int>(std::ceil(r.x0 / kResolution_m - 1e-9));
    const int c1 = static_cast<int>(std::floor(r.x1 / kResolution_m + 1e-9));
    const int r0 = rows - 1 - static_cast<int>(std::floor(r.y1 / kResolution_m + 1e-9));
    const int r1 = rows - 1 - static_cast<int>(std::ceil(r.y0 / kResolution_m - 1e-9));
    cv::rectangle(raster, cv::Point(c0, r0), cv::Point(c1, r1), cv::Scalar(0), cv::FILLED);
  }
  const std::string png = (fs::path(dir) / (stem + ".png")).string();
  if (!cv::imwrite(png, raster)) throw Error(png, "", "cannot write the generated plan");

  const std::string dxf_path = (fs::path(dir) / (stem + ".dxf")).string();
  DL_Dxf dxf;
  std::unique_ptr<DL_WriterA> dw(dxf.out(dxf_path.c_str(), DL_Codes::AC1015));
  if (!dw) throw Error(dxf_path, "", "cannot write the generated DXF");
  dxf.writeHeader(*dw);
  dw->dxfString(9, "$INSUNITS");
  dw->dxfInt(70, 6);  // metres
  dw->sectionEnd();
  dw->sectionTables();
  dxf.writeVPort(*dw);
  dw->tableLinetypes(1);
  dxf.writeLinetype(*dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw->tableEnd();
  dw->tableLayers(4);
  dxf.writeLayer(*dw, DL_LayerData("0", 0), DL_Attributes("", 7, 0, "CONTINUOUS", 1.0));
  for (const GeneratedLayer layer : {GeneratedLayer::Exterior, GeneratedLayer::Interior, GeneratedLayer::Column}) {
    dxf.writeLayer(*dw, DL_LayerData(layerName(layer), 0), DL_Attributes("", 7, 0, "CONTINUOUS", 1.0));
  }
  dw->tableEnd();
  dw->tableStyle(1);
  dxf.writeStyle(*dw, DL_StyleData("standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw->tableEnd();
  dxf.writeView(*dw);
  dxf.writeUcs(*dw);
  dw->tableAppid(1);
  dxf.writeAppid(*dw, "ACAD");
  dw->tableEnd();
  dxf.writeDimStyle(*dw, 1, 1, 1, 1, 1);
  dxf.writeBlockRecord(*dw);
  dw->tableEnd();
  dw->sectionEnd();
  dw->sectionBlocks();
  dxf.writeBlock(*dw, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Model_Space");
  dxf.writeBlock(*dw, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
  dxf.writeEndBlock(*dw, "*Paper_Space");
  dw->sectionEnd();
  dw->sectionEntities();
  for (const PlanRectangle& r : site.solids) {
    const DL_Attributes attributes(layerName(r.layer), 256, -1, "BYLAYER", 1.0);
    dxf.writePolyline(*dw, DL_PolylineData(4, 0, 0, 1), attributes);  // closed outline
    for (const auto& [x, y] : {std::pair{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}) {
      dxf.writeVertex(*dw, DL_VertexData(x, y, 0.0, 0.0));
    }
    dxf.writePolylineEnd(*dw);
  }
  dw->sectionEnd();
  dxf.writeObjects(*dw);
  dxf.writeObjectsEnd(*dw);
  dw->dxfEOF();
  dw->close();

  // One sidecar serves both plan files (same stem): raster metric and the DXF layer roles.
  writeTextFileAtomically((fs::path(dir) / (stem + ".yaml")).string(),
                          "# written by mvp_slam simulate (procedural site)\n"
                          "resolution: 0.01\norigin: [0.0, 0.0]\ndxf_units: m\n"
                          "layers:\n  default: ignore\n  map:\n"
                          "    - {name: exterior, class: exterior}\n"
                          "    - {name: interior, class: interior}\n"
                          "    - {name: column, class: column}\n");
  return png;
}

}  // namespace mvp::sim
