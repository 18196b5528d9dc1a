// findProjectFile: the project's own files are found from any working directory, whatever the build folder.
#include "core/io/project_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

namespace fs = std::filesystem;

// Runs the test body from another working directory and comes back.
class FromAnotherDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    fs::current_path(test::scratchDir());
  }
  void TearDown() override { fs::current_path(previous_); }

 private:
  fs::path previous_;
};

TEST_F(FromAnotherDirectory, AProjectFileIsFoundFromElsewhere) {
  const std::string found = findProjectFile("configs/full.yaml");
  EXPECT_TRUE(fs::exists(found)) << found;
  EXPECT_TRUE(fs::equivalent(found, fs::path(MVP_SOURCE_DIR) / "configs/full.yaml")) << found;
}

TEST_F(FromAnotherDirectory, AFileOfTheWorkingDirectoryComesFirst) {
  fs::create_directories("configs");
  std::ofstream("configs/full.yaml") << "description: local\n";
  EXPECT_EQ(findProjectFile("configs/full.yaml"), "configs/full.yaml");
}

TEST_F(FromAnotherDirectory, AbsoluteAndMissingPathsComeBackUnchanged) {
  EXPECT_EQ(findProjectFile("/no/such/file.yaml"), "/no/such/file.yaml");
  EXPECT_EQ(findProjectFile("configs/no_such_config.yaml"), "configs/no_such_config.yaml");
}

}  // namespace
}  // namespace mvp
