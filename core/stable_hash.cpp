#include "core/stable_hash.hpp"

#include <cstdint>
#include <cstdio>

namespace mvp {

std::string stableHash(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[9];
  std::snprintf(hex, sizeof(hex), "%08x", static_cast<unsigned>((hash >> 32) ^ (hash & 0xffffffffu)));
  return hex;
}

}  // namespace mvp
