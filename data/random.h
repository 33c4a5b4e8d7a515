// Seeded random numbers for the simulator: one std::mt19937_64 per noise source.
//
// Seed derivation (documented in data/README.md, stable across releases):
//   DeriveSeed(seed, flight_index, source) =
//       SplitMix64(SplitMix64(SplitMix64(seed) ^ flight_index) ^ source)
// where SplitMix64 is Steele, Lea & Flood's finaliser (2014), flight_index is 0-based and
// `source` is a RandomSource value. Every source of every flight gets its own engine, so
// adding draws to one source never shifts another.
//
// The variates are computed here from the engine's raw 64-bit output (std::mt19937_64 is
// fully specified by the C++ standard) instead of std::normal_distribution, whose
// algorithm is implementation-defined: the same seed gives the same numbers with any
// standard library.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace adsbtrack {

enum class RandomSource : std::uint64_t {
  kMission = 1,             // mission geometry, speeds, heights, wind
  kHorizontalPosition = 2,  // grid east/north position noise
  kVerticalPosition = 3,    // altitude noise
  kVelocity = 4,            // grid velocity noise (3 components)
  kDrop = 5,                // dropped messages (harsh)
  kJitter = 6,              // timestamp jitter (harsh)
  kOutlier = 7,             // outlier selection (harsh)
  kAircraftClass = 8,       // the flight's aircraft class (broad)
  kNoiseFactor = 9,         // the flight's observation-noise factor (broad)
};

inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

inline std::uint64_t DeriveSeed(std::uint64_t seed, int flight_index, RandomSource source) {
  return SplitMix64(SplitMix64(SplitMix64(seed) ^ static_cast<std::uint64_t>(flight_index)) ^
                    static_cast<std::uint64_t>(source));
}

inline std::mt19937_64 MakeEngine(std::uint64_t seed, int flight_index, RandomSource source) {
  return std::mt19937_64(DeriveSeed(seed, flight_index, source));
}

// Uniform on the open interval (0, 1), 53 random bits.
inline double UniformOpen01(std::mt19937_64& engine) {
  return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53;
}

// Uniform on [lo, hi).
inline double Uniform(std::mt19937_64& engine, double lo, double hi) {
  return lo + (hi - lo) * UniformOpen01(engine);
}

// Standard normal by Box-Muller (two uniforms per variate; the sine branch is unused).
inline double StandardNormal(std::mt19937_64& engine) {
  const double u1 = UniformOpen01(engine);
  const double u2 = UniformOpen01(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace adsbtrack
