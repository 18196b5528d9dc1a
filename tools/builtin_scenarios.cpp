#include "tools/builtin_scenarios.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace mvp::tools {

std::string builtinScenarioDir() {
  std::error_code ec;
  if (fs::is_directory("configs/scenarios", ec)) return "configs/scenarios";
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path candidate = exe.parent_path().parent_path().parent_path() / "configs" / "scenarios";
    if (fs::is_directory(candidate, ec)) return candidate.string();
  }
  return "configs/scenarios";
}

}  // namespace mvp::tools
