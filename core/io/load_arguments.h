// The loading arguments as a user writes them, checked alike for a command's flags
// (cli/cli_flags.h) and the Python package's keywords (python/adsbtrack_module.cc); each
// message names the argument with `prefix`: "--" for a flag, "" for a keyword.
#pragma once

#include <optional>
#include <string>

namespace adsbtrack {

// The longest gap_s accepted: a year.
constexpr double kMaxGapS = 3.2e7;

// Throws UsageError unless central_meridian_deg is unset (nullopt) or in [-180, 180] (a
// NaN given is not: the flag's NaN default means unset only when the user gave none) and
// gap_s is in (0, kMaxGapS].
void CheckGridAndGap(const std::string& prefix, std::optional<double> central_meridian_deg,
                     double gap_s);

// origin "file": false (one grid per file); "track": true (one per track); anything else
// throws UsageError.
bool GridPerTrackFromOrigin(const std::string& prefix, const std::string& origin);

}  // namespace adsbtrack
