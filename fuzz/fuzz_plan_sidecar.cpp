// libFuzzer: any bytes as a plan sidecar YAML. Parsing must either succeed or throw mvp::Error.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "floorplan/plan_sidecar.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mvp::parsePlanSidecar(text, "fuzz.yaml");
  } catch (const mvp::Error&) {
  }
  return 0;
}
