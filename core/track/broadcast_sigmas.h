// What an aircraft says of its own accuracy, as per-axis standard deviations with the
// category each came from: the shared vocabulary of the Mode S reader, which derives them
// (core/io/modes/accuracy.h, BroadcastSigmasOf), and of the noise code, which puts them into
// R (core/noise/broadcast_noise.h).
//
//   position: per-axis horizontal sigma, m, from NACp (ADS-B versions 1, 2) or NUCp
//             (version 0), east and north alike;
//   velocity: per-axis horizontal sigma, m/s, from NACv (versions 1, 2) or NUCr (version 0).
// A component the aircraft has not given (category 0, reserved, not heard) is kNone, its
// sigma NaN. Equality compares category and value only (the sigma follows from them).
#pragma once

#include <cmath>
#include <limits>
#include <string>

namespace adsbtrack {

enum class BroadcastCategory { kNone, kNacp, kNucp, kNacv, kNucr };

struct BroadcastSigma {
  BroadcastCategory category = BroadcastCategory::kNone;
  int value = 0;  // the category's number, e.g. 9 for NACp 9
  double sigma = std::numeric_limits<double>::quiet_NaN();

  bool known() const { return category != BroadcastCategory::kNone; }
  bool operator==(const BroadcastSigma& other) const {
    return category == other.category && (!known() || value == other.value);
  }
  bool operator!=(const BroadcastSigma& other) const { return !(*this == other); }
};

struct BroadcastSigmas {
  BroadcastSigma position;  // m
  BroadcastSigma velocity;  // m/s

  bool operator==(const BroadcastSigmas& other) const {
    return position == other.position && velocity == other.velocity;
  }
  bool operator!=(const BroadcastSigmas& other) const { return !(*this == other); }
};

// "NACp", "NUCp", "NACv", "NUCr"; "estimate" for kNone (the fallback, broadcast_noise.h).
inline const char* BroadcastCategoryName(BroadcastCategory category) {
  switch (category) {
    case BroadcastCategory::kNacp: return "NACp";
    case BroadcastCategory::kNucp: return "NUCp";
    case BroadcastCategory::kNacv: return "NACv";
    case BroadcastCategory::kNucr: return "NUCr";
    case BroadcastCategory::kNone: break;
  }
  return "estimate";
}

// "NACp 9", or "estimate" when not known.
inline std::string BroadcastSigmaLabel(const BroadcastSigma& sigma) {
  if (!sigma.known()) return "estimate";
  return std::string(BroadcastCategoryName(sigma.category)) + " " + std::to_string(sigma.value);
}

}  // namespace adsbtrack
