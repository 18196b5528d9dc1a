#pragma once
// One entry point for any plan file: `.png` (raster) or `.dxf` (CAD), by extension, case-insensitive.
#include <string>

#include "floorplan/floor_plan.hpp"

namespace mvp {

FloorPlan loadFloorPlan(const std::string& path);

}  // namespace mvp
