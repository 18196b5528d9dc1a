#pragma once
// A hash that stays the same across builds and runs (std::hash need not), for keys that live on disk.
#include <string>

namespace mvp {

// FNV-1a over the bytes, folded to 32 bits: 8 hex digits.
std::string stableHash(const std::string& text);

}  // namespace mvp
