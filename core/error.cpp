#include "core/error.hpp"

namespace mvp {
namespace {

std::string composeMessage(const std::string& source, const std::string& location,
                           const std::string& reason) {
  std::string message = source.empty() ? std::string("error") : source;
  if (!location.empty()) message += ", " + location;
  message += ": " + reason;
  // One line on the terminal, whatever the reason contains.
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return message;
}

}  // namespace

Error::Error(std::string source, std::string location, std::string reason)
    : std::runtime_error(composeMessage(source, location, reason)),
      source_(std::move(source)),
      location_(std::move(location)),
      reason_(std::move(reason)) {}

std::string lineLocation(std::size_t line) { return "line " + std::to_string(line); }

}  // namespace mvp
