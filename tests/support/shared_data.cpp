#include "tests/support/shared_data.hpp"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

namespace fs = std::filesystem;

namespace mvp::test {
namespace {

// Removes the scratch folders of the passed tests when the test program ends: the end-to-end tests
// render hundreds of MB of images each, and a suite that keeps them all fills a CI machine's disk. (At
// the program's end, not the test's: a dataset rendered once per program lives in the scratch folder of
// the test that first asked for it.) A failed test keeps its folder for a look, and
// MVP_KEEP_TEST_SCRATCH=1 keeps every folder.
class ScratchCleaner : public ::testing::EmptyTestEventListener {
 public:
  void add(const std::string& test, const fs::path& dir) { dirs_[test].push_back(dir); }

  void OnTestEnd(const ::testing::TestInfo& info) override {
    const auto it = dirs_.find(std::string(info.test_suite_name()) + "." + info.name());
    if (it == dirs_.end()) return;
    if (info.result() != nullptr && info.result()->Passed()) {
      passed_.insert(passed_.end(), it->second.begin(), it->second.end());
    }
    dirs_.erase(it);
  }

  void OnTestProgramEnd(const ::testing::UnitTest& /*unit_test*/) override {
    std::error_code ec;
    for (const fs::path& dir : passed_) fs::remove_all(dir, ec);
  }

 private:
  std::map<std::string, std::vector<fs::path>> dirs_;
  std::vector<fs::path> passed_;
};

ScratchCleaner* scratchCleaner() {
  static ScratchCleaner* cleaner = [] {
    auto* created = new ScratchCleaner;  // owned by gtest's listener list from here on
    ::testing::UnitTest::GetInstance()->listeners().Append(created);
    return created;
  }();
  return cleaner;
}

bool keepScratch() {
  const char* keep = std::getenv("MVP_KEEP_TEST_SCRATCH");
  return keep != nullptr && std::string(keep) == "1";
}

}  // namespace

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
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  std::string name = info ? test : "scratch";
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const fs::path dir = fs::path(MVP_BINARY_DIR) / "test_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (info != nullptr && !keepScratch()) scratchCleaner()->add(test, dir);
  return dir.string();
}

}  // namespace mvp::test
