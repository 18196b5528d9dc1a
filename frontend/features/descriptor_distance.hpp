#pragma once
// Hamming distance between two 256-bit ORB descriptors (32 bytes each).
#include <bit>
#include <cstdint>
#include <cstring>

namespace mvp {

constexpr int kOrbDescriptorBytes = 32;

inline int descriptorDistance(const unsigned char* a, const unsigned char* b) {
  int distance = 0;
  for (int i = 0; i < kOrbDescriptorBytes; i += 8) {
    std::uint64_t wa, wb;  // memcpy: descriptor rows carry no alignment guarantee
    std::memcpy(&wa, a + i, 8);
    std::memcpy(&wb, b + i, 8);
    distance += std::popcount(wa ^ wb);
  }
  return distance;
}

}  // namespace mvp
