#include "core/io/project_file.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace mvp {

std::string findProjectFile(const std::string& path) {
  std::error_code ec;
  if (fs::path(path).is_absolute() || fs::exists(path, ec)) return path;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path candidate = exe.parent_path().parent_path().parent_path() / path;
    if (fs::exists(candidate, ec)) return candidate.string();
  }
  const fs::path in_source = fs::path(MVP_PROJECT_SOURCE_DIR) / path;
  if (fs::exists(in_source, ec)) return in_source.string();
  return path;
}

}  // namespace mvp
