#include "floorplan/floor_plan_loader.hpp"

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "floorplan/dxf_plan_loader.hpp"
#include "floorplan/raster_plan_loader.hpp"

namespace mvp {

FloorPlan loadFloorPlan(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return loadRasterPlan(path);
  if (ext == ".dxf") return loadDxfPlan(path);
  throw Error(path, "", "unknown plan format '" + ext + "' (expected .png or .dxf)");
}

}  // namespace mvp
