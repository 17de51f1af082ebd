#pragma once
// Seeds derived from seeds: every random choice flows from one seed, and each stream (an object's
// uncertainty samples, a perturbed replay's draw) gets its own generator seed from (seed, index).
#include <cstdint>

namespace clutterplan {

/// SplitMix64 of (seed, index): decorrelated generator seeds for consecutive indices.
constexpr std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace clutterplan
