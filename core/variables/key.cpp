#include "core/variables/key.hpp"

#include <cctype>
#include <charconv>

#include "core/error.hpp"

namespace mvp {

Key Key::parse(const std::string& text) {
  if (text.size() < 2 || !std::isalpha(static_cast<unsigned char>(text[0]))) {
    throw Error("key", "", "'" + text + "' is not a key (expected a letter and an index, e.g. X12)");
  }
  std::uint64_t index = 0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data() + 1, end, index);
  if (ec != std::errc() || stop != end) {
    throw Error("key", "", "'" + text + "' is not a key (expected a letter and an index, e.g. X12)");
  }
  return Key(text[0], index);
}

std::string Key::str() const { return std::string(1, symbol_) + std::to_string(index_); }

}  // namespace mvp
