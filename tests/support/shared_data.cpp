#include "tests/support/shared_data.hpp"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace mvp::test {

std::string sharedDataPath(const std::string& relative) {
  const char* env = std::getenv("MVP_SHARED_DATA");
  const fs::path root = env ? fs::path(env) : fs::path(MVP_SOURCE_DIR) / ".." / "shared" / "data";
  const fs::path path = root / relative;
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  return fs::weakly_canonical(path).string();
}

std::string scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "scratch";
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const fs::path dir = fs::path(MVP_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace mvp::test
