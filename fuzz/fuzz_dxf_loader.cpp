// libFuzzer: any bytes as a DXF file. The loader must either build a plan or throw mvp::Error; a crash,
// a sanitizer report or any other exception is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "floorplan/dxf_plan_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mvp::DxfPlanOptions options;
  // A small floor at a coarse raster keeps each run fast enough for many runs per second.
  options.max_extent_m = 100.0;
  options.raster_resolution_m = 0.05;
  try {
    mvp::dxfPlanFromText(text, "fuzz.dxf", {}, options);
  } catch (const mvp::Error&) {
  }
  return 0;
}
