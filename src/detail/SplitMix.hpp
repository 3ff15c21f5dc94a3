#pragma once

#include <cstdint>

namespace stp::detail {

/// SplitMix64 (Steele, Lea, Flood 2014): a fixed, portable 64-bit mixer used to derive seeds and
/// hashes, so that results do not depend on a standard library's random distributions.
inline std::uint64_t splitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace stp::detail
