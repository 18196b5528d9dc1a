#pragma once
// Access to ../shared/data from tests. Tests that need it skip with a message when it is absent, so the
// suite passes on a machine that has only the repository.
#include <gtest/gtest.h>

#include <string>

namespace mvp::test {

// Absolute path of `relative` under the shared data folder (../shared/data from the project root, or
// $MVP_SHARED_DATA when set). Empty when the file or folder does not exist.
std::string sharedDataPath(const std::string& relative);

// A fresh, empty scratch folder under the build tree, unique per test. It is removed at the end of the
// test program when its test passed (kept when it failed, or when MVP_KEEP_TEST_SCRATCH=1).
std::string scratchDir();

}  // namespace mvp::test

// Declares `var` as the path of `relative`, or skips the current test when it is absent.
#define MVP_SHARED_DATA_OR_SKIP(var, relative)                                   \
  const std::string var = ::mvp::test::sharedDataPath(relative);                 \
  if (var.empty()) {                                                             \
    GTEST_SKIP() << "shared data not found: ../shared/data/" << (relative)       \
                 << " (set MVP_SHARED_DATA or place the shared folder beside the repo)"; \
  }
