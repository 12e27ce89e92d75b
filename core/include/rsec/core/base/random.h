#pragma once
// Seeded random streams. Parallel code draws from a stream per (seed, index),
// so its results never depend on how work is scheduled.
#include <cstdint>
#include <random>

namespace rsec {

using Rng = std::mt19937_64;

// SplitMix64 finaliser: decorrelates nearby (seed, index) pairs.
constexpr std::uint64_t mixBits(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The stream for one index of one seeded computation; `salt` separates the
// purposes (sampling, queries, ...) that share a seed.
inline Rng indexedStream(std::uint64_t seed, std::uint64_t salt, std::uint64_t index) {
  return Rng(mixBits(mixBits(seed ^ mixBits(salt)) + index));
}

// One uniform draw in [0, 1) keyed by (seed, salt, index), without a stream:
// a counter-based generator (SplitMix64 of the key), for draws made in any
// order or again, cheaply.
constexpr double uniformAt(std::uint64_t seed, std::uint64_t salt, std::uint64_t index) {
  return static_cast<double>(mixBits(mixBits(seed ^ mixBits(salt)) + index) >> 11) * 0x1.0p-53;
}

inline double uniform01(Rng& rng) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }

}  // namespace rsec
