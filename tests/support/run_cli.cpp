#include "tests/support/run_cli.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>

namespace mvp::test {

CliResult runCli(const std::string& arguments) {
  const std::string command = std::string(MVP_BINARY_DIR) + "/bin/mvp_slam " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (pipe && fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::size_t lineCount(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

}  // namespace mvp::test
