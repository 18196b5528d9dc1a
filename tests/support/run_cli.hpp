#pragma once
// Runs the built `mvp_slam` program, as a user would, for the command-line tests.
#include <cstddef>
#include <string>

namespace mvp::test {

struct CliResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

// `arguments` are passed through the shell after build/bin/mvp_slam.
CliResult runCli(const std::string& arguments);

std::size_t lineCount(const std::string& text);

}  // namespace mvp::test
