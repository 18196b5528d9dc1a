#pragma once
// The one exception type of the project: every load, parse or validation failure throws it, carrying
// where (a file, plus a line or a key path) and why. The CLI prints what() on one line.
#include <stdexcept>
#include <string>

namespace mvp {

class Error : public std::runtime_error {
 public:
  // `source` is a file path (or another input name); `location` is "line 12", "key modules[2].params.x"
  // or empty; `reason` says what is wrong, in words a user can act on.
  Error(std::string source, std::string location, std::string reason);

  const std::string& source() const { return source_; }
  const std::string& location() const { return location_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string source_;
  std::string location_;
  std::string reason_;
};

// Shorthand for the common "file, line N" location.
std::string lineLocation(std::size_t line);

}  // namespace mvp
